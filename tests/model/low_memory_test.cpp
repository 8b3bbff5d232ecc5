// Opening a model where address space is scarce (a host near its RLIMIT_AS, `ulimit -v`) fails
// with MNK_ENOMEM and a message, never a crash: each open runs in a forked child under a limit
// a little above what the child already uses, from nothing to well past what the open needs.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "manikin/manikin.h"

namespace {

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define MANIKIN_SANITIZED 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(MANIKIN_SANITIZED)
constexpr bool kSanitized = true;  // the sanitizers reserve terabytes of shadow address space
#else
constexpr bool kSanitized = false;
#endif

// VmSize of this process in bytes (the address space RLIMIT_AS counts).
long long address_space_bytes() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmSize:", 0) == 0) return std::stoll(line.substr(7)) * 1024;
  return -1;
}

// The child's exit code: 0 opened (and a synthesizer made), 1 MNK_ENOMEM with a message,
// 2 another status; a crash shows as a signal.
int open_under_limit(const std::string& path, int load, long long extra_bytes) {
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const rlim_t limit = static_cast<rlim_t>(address_space_bytes() + extra_bytes);
    const rlimit lim{limit, limit};
    if (::setrlimit(RLIMIT_AS, &lim) != 0) ::_exit(3);
    mnk_model_options o = MNK_MODEL_OPTIONS_INIT;
    o.load = load;
    mnk_model* model = nullptr;
    int rc = mnk_model_open(&model, path.c_str(), &o);
    mnk_synth* synth = nullptr;
    if (rc == MNK_OK) rc = mnk_synth_new(&synth, model);
    mnk_synth_free(synth);
    mnk_model_free(model);
    if (rc == MNK_OK) ::_exit(0);
    const std::string message = mnk_error_last()->message;
    ::_exit(rc == MNK_ENOMEM && !message.empty() ? 1 : 2);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

TEST(ModelLowMemory, OpenUnderALowAddressSpaceLimitIsEnomemNotACrash) {
  if (kSanitized) GTEST_SKIP() << "RLIMIT_AS cannot be applied under a sanitizer's shadow memory";
  const std::string path = std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  if (!std::ifstream(path)) GTEST_SKIP() << "no " << path;
  int enomem = 0, opened = 0;
  for (int load : {MNK_MODEL_LOAD_AUTO, MNK_MODEL_LOAD_MMAP, MNK_MODEL_LOAD_READ}) {
    for (long long mb : {0, 4, 16, 32, 64, 128, 1024}) {
      SCOPED_TRACE("load " + std::to_string(load) + ", limit +" + std::to_string(mb) + " MB");
      const int status = open_under_limit(path, load, mb << 20);
      ASSERT_TRUE(WIFEXITED(status)) << "the child died of signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      const int code = WEXITSTATUS(status);
      EXPECT_TRUE(code == 0 || code == 1) << "status other than MNK_OK or MNK_ENOMEM (exit " << code << ")";
      enomem += code == 1;
      opened += code == 0;
    }
  }
  EXPECT_GE(enomem, 2);   // the small limits refuse
  EXPECT_GE(opened, 1);   // a generous one opens
}

}  // namespace
