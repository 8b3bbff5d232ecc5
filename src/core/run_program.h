// Runs an external program as a separate process (posix_spawn, no shell, so no quoting issues):
// the one way manikin uses tools whose licence forbids linking (TetGen is AGPL).
#pragma once

#include <string>
#include <vector>

namespace mnk {

struct RunOptions {
  double timeout_seconds = 600;  // > 0; the process is killed (SIGKILL) when it runs longer
  std::string output_path;       // where its stdout and stderr go; empty: /dev/null
};

struct RunResult {
  int exit_code = -1;      // the exit status when it exited, else -1
  int signal = 0;          // the signal that ended it, else 0
  bool timed_out = false;  // we killed it after timeout_seconds
  bool ok() const { return exit_code == 0 && signal == 0 && !timed_out; }
};

// The absolute path of `program`: itself when it contains a '/', else the first executable
// PATH entry that holds it. Empty when there is none.
std::string find_program(const std::string& program);

// Runs `program` with `args` (argv[1..]). NotFoundError when the program is not found or is
// not executable (the message names the PATH searched), IoError when it cannot be started.
// A non-zero exit, a signal or a timeout is reported in the result, not thrown.
RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const RunOptions& options);

// The last `max_lines` non-empty lines of a text file (an external tool's message), joined by
// "; ". Empty when the file cannot be read.
std::string tail_lines(const std::string& path, int max_lines);

}  // namespace mnk
