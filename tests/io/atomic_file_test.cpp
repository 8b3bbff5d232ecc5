#include "io/atomic_file.h"

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "io/mesh_io.h"

namespace mnk::io {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& p) { std::ofstream(p) << "partial"; }

// A process id that is certainly not running: a child that has exited and been reaped.
pid_t dead_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  int status = 0;
  ::waitpid(child, &status, 0);
  return child;
}

TEST(AtomicFile, RemovesOnlyTheTemporaryFilesOfDeadWritersOfTheSamePath) {
  const fs::path dir = fs::temp_directory_path() / ("mnk-atomic-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "out.bin";
  const fs::path stale = dir / ("out.bin.partial-" + std::to_string(dead_pid()) + "-0");
  const fs::path live = dir / ("out.bin.partial-" + std::to_string(::getppid()) + "-3");  // a running process
  const fs::path other = dir / ("other.bin.partial-" + std::to_string(dead_pid()) + "-0");  // another file's
  const fs::path odd = dir / "out.bin.partial-notapid";
  for (const fs::path& p : {stale, live, other, odd}) touch(p);

  write_file_atomically(out.string(), "bytes");

  EXPECT_EQ(read_file_bytes(out.string()), "bytes");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_TRUE(fs::exists(odd));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mnk::io
