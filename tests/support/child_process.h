// Runs test code in a forked child, so that a kill or a resource limit (RLIMIT_FSIZE for a full
// disk) hits only the child.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <functional>

#include <gtest/gtest.h>

namespace mnk::test {

// Runs `body` in a forked child and returns its wait status (the child's exit code is what
// `body` returns; 98 when it throws). The child leaves with _exit, so that nothing of the parent
// (GoogleTest's state, static destructors) runs twice. `while_running` gets the child's pid.
template <class Body>
int in_child(Body body, const std::function<void(pid_t)>& while_running = {}) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) ADD_FAILURE() << "fork failed";
  if (pid == 0) {
    int code = 99;
    try {
      code = body();
    } catch (...) {
      code = 98;
    }
    std::fflush(nullptr);
    ::_exit(code);
  }
  if (while_running) while_running(pid);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

}  // namespace mnk::test
