// A population build survives what long work meets: SIGKILL at random points (each time resumed,
// the final file is byte for byte the file of an uninterrupted build), a full disk (a tiny
// RLIMIT_FSIZE) and an unwritable output (IoError / MNK_EIO naming the path, and never a file
// that reads as complete). The builds run in forked children, so that a kill or a file size
// limit hits only them; the stand-in measure keeps each fit at a few milliseconds.
#include <gtest/gtest.h>

#include <signal.h>
#include <time.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <random>
#include <string>

#include "core/error.h"
#include "io/mesh_io.h"
#include "manikin/population.h"
#include "population/ansur_items.h"
#include "population/population_builder.h"
#include "population/population_file.h"
#include "support/child_process.h"
#include "population/standin_measure.h"
#include "support/shared_fixtures.h"
#include "support/test_data.h"

namespace mnk::population {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("mnk_crash_" + std::to_string(::getpid()) + "_" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string file(const std::string& leaf) const { return (path / leaf).string(); }
  // Every entry but the ones named: a failed write must leave no temporary file behind.
  std::vector<std::string> others(std::initializer_list<std::string> keep) const {
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(path)) {
      const std::string leaf = e.path().filename().string();
      if (std::find(keep.begin(), keep.end(), leaf) == keep.end()) left.push_back(leaf);
    }
    return left;
  }
};

// 12 women and 12 men of the whole file, one thread (so that record order, and with it every
// byte of the file, is the same in every run), two Levenberg-Marquardt steps.
BuildOptions small_build(const std::string& output) {
  BuildOptions o;
  o.shared_dir = test::shared_dir();
  o.output = output;
  o.limit_per_gender = 12;
  o.threads = 1;
  o.fit.max_iterations = 2;
  return o;
}

using test::in_child;  // support/child_process.h

// CPU seconds this process has used (all its threads).
double cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The kernel sends this process SIGKILL once it has used `seconds` more CPU time (a POSIX timer
// on the process CPU clock; the child's own progress, whatever the load of the machine).
void kill_after_cpu_seconds(double seconds) {
  sigevent ev{};
  ev.sigev_notify = SIGEV_SIGNAL;
  ev.sigev_signo = SIGKILL;
  timer_t timer;
  if (::timer_create(CLOCK_PROCESS_CPUTIME_ID, &ev, &timer) != 0) ::_exit(96);
  const auto ns = static_cast<long long>(std::max(seconds, 1e-6) * 1e9);
  itimerspec when{};
  when.it_value.tv_sec = static_cast<time_t>(ns / 1000000000);
  when.it_value.tv_nsec = static_cast<long>(ns % 1000000000);
  if (::timer_settime(timer, 0, &when, nullptr) != 0) ::_exit(96);
}

// The child's side of a size-limited build: IoError naming the output is exit 0.
int build_expecting_io_error(const BuildOptions& o, rlim_t file_size_limit) {
  ::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing the process
  const rlimit lim{file_size_limit, file_size_limit};
  if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) return 97;
  try {
    build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  } catch (const IoError& e) {
    const std::string m = e.what();
    std::fprintf(stderr, "child: %s\n", m.c_str());
    return m.find(o.output) != std::string::npos && m.find("File too large") != std::string::npos ? 0 : 2;
  }
  return 3;
}

TEST(PopulationCrashSafety, TwentyKillsAtRandomPointsThenResumeGiveTheUninterruptedFile) {
  TempDir dir;
  test::fitting_body_model();  // loaded once, before any fork
  const std::string reference = dir.file("reference.mnkp"), killed = dir.file("killed.mnkp");

  // The uninterrupted build, timed in CPU time of this process (a loaded machine stretches the
  // wall time, not the CPU time): setup (reading ANSUR II, the fitters) until the first progress
  // call, then the fits.
  BuildOptions o = small_build(reference);
  const double start = cpu_seconds();
  double setup = -1;
  o.progress = [&](std::size_t, std::size_t) {
    if (setup < 0) setup = cpu_seconds() - start;
    return true;
  };
  const BuildSummary whole = build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  const double total = cpu_seconds() - start;
  ASSERT_EQ(whole.total, 24u);
  ASSERT_EQ(whole.fitted, 24u);
  const std::string want = io::read_file_bytes(reference);

  // 20 kills: the first during setup (it may hit the file's creation), the others while the
  // child fits and writes. Each kill is timed off the child's own progress, not off the clock:
  // the child counts its progress calls (the end of its setup, then each record written) and
  // after 0 or 1 records arms a timer on its own CPU clock for a uniform random time of up to
  // 1.5 records, which sends it SIGKILL. So every kill lands at a random point of a record, and
  // however loaded the machine is, a trial runs on for at most about 2.5 records: together the
  // kills cover about the whole build, and each trial that waited a record adds one.
  std::mt19937_64 rng(20260417);
  const double per_record = std::max(total - setup, 1e-4) / 24;
  std::size_t records_seen = 0, torn = 0, kills = 0, grew = 0;
  BuildOptions k = small_build(killed);
  for (int trial = 0; trial < 20; ++trial) {
    const double delay = trial == 0 ? std::uniform_real_distribution<double>(0, setup)(rng)
                                    : std::uniform_real_distribution<double>(0, 1.5 * per_record)(rng);
    const int records_first = trial == 0 ? -1 : static_cast<int>(rng() % 2);
    const int status = in_child([&] {
      int calls = 0;
      if (records_first < 0) kill_after_cpu_seconds(delay);
      k.progress = [&](std::size_t, std::size_t) {
        if (calls++ == records_first) kill_after_cpu_seconds(delay);  // the setup, then records_first records
        return true;
      };
      build_population(k, test::fitting_body_model(), test::standin_measure, test::standin_measure);
      return 0;
    });
    if (WIFSIGNALED(status)) {
      EXPECT_EQ(WTERMSIG(status), SIGKILL);
      ++kills;
    } else {
      EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "trial " << trial << ": status " << status;
    }
    if (!fs::exists(killed)) continue;  // killed before the header was in place: nothing to resume
    // Whatever the kill left is an unfinished build or a finished one, never a damaged file.
    try {
      const PopulationFile f = read_population(killed, true);
      grew += f.records.size() > records_seen;
      records_seen = f.records.size();
    } catch (const CorruptError& e) {
      EXPECT_NE(std::string(e.what()).find("the last record is truncated"), std::string::npos) << e.what();
      ++torn;
    }
  }
  // The last resume finishes the file.
  const BuildSummary rest = build_population(k, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  EXPECT_EQ(rest.skipped + rest.fitted, 24u);
  const PopulationFile got = read_population(killed);
  const PopulationFile ref = read_population(reference);
  ASSERT_TRUE(got.complete);
  ASSERT_EQ(got.records.size(), ref.records.size());
  for (std::size_t r = 0; r < ref.records.size(); ++r) {
    SCOPED_TRACE("record " + std::to_string(r));
    EXPECT_EQ(got.records[r].subject_id, ref.records[r].subject_id);
    EXPECT_EQ(got.records[r].coefficients, ref.records[r].coefficients);
    EXPECT_EQ(got.records[r].measured, ref.records[r].measured);
    EXPECT_EQ(got.records[r].vertices, ref.records[r].vertices);
  }
  EXPECT_TRUE(io::read_file_bytes(killed) == want) << "the resumed file differs from the uninterrupted one";
  EXPECT_TRUE(dir.others({"reference.mnkp", "killed.mnkp"}).empty());
  std::printf("kill-resume: 20 trials, %zu killed while running, %zu left a torn last record, %zu added records; "
              "setup %.3f s, uninterrupted build %.3f s (CPU); %zu of 24 records before the last resume; final file "
              "identical: %s\n",
              kills, torn, grew, setup, total, records_seen, io::read_file_bytes(killed) == want ? "yes" : "no");
  EXPECT_GE(grew, 5u) << "too few kills landed after a record: the trials did not cover the build";
}

TEST(PopulationCrashSafety, DiskFullWhileCreatingLeavesNoFile) {
  TempDir dir;
  test::fitting_body_model();
  const BuildOptions o = small_build(dir.file("full.mnkp"));
  const int status = in_child([&] { return build_expecting_io_error(o, 4096); });
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "expected IoError naming the path and EFBIG";
  EXPECT_FALSE(fs::exists(o.output));
  EXPECT_TRUE(dir.others({}).empty()) << dir.others({}).front();
}

TEST(PopulationCrashSafety, DiskFullAfterSomeRecordsLeavesAnUnfinishedFileThatResumes) {
  TempDir dir;
  test::fitting_body_model();
  // Where the first record ends and about how long one is: complete builds of the first one
  // and the first two subjects (the 20-byte trailer left out).
  BuildOptions one = small_build(dir.file("one.mnkp")), two = small_build(dir.file("two.mnkp"));
  one.limit = 1;
  two.limit = 2;
  build_population(one, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  build_population(two, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  const auto end_of_first = fs::file_size(one.output) - 20, end_of_second = fs::file_size(two.output) - 20;
  const rlim_t limit = static_cast<rlim_t>(end_of_first + (end_of_second - end_of_first) / 2);  // inside record 2

  const BuildOptions o = small_build(dir.file("full.mnkp"));
  const int status = in_child([&] { return build_expecting_io_error(o, limit); });
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 0) << "expected IoError naming the path and EFBIG";
  ASSERT_TRUE(fs::exists(o.output));
  EXPECT_LE(fs::file_size(o.output), limit);
  EXPECT_THROW(read_population(o.output), CorruptError);  // never reads as complete
  // Resumed without the limit, it finishes like any interrupted build.
  const BuildSummary s = build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
  EXPECT_EQ(s.skipped + s.fitted, 24u);
  EXPECT_GE(s.skipped, 1u);
  EXPECT_TRUE(read_population(o.output).complete);
  EXPECT_TRUE(dir.others({"one.mnkp", "two.mnkp", "full.mnkp"}).empty());
}

TEST(PopulationCrashSafety, UnwritableOutputIsAnIoErrorNamingThePath) {
  TempDir dir;
  const std::string plain = dir.file("plain");
  io::write_file_bytes(plain, "not a folder");
  for (const std::string& out : {plain + "/x.mnkp", dir.path.string()}) {
    SCOPED_TRACE(out);
    const BuildOptions o = small_build(out);
    try {
      build_population(o, test::fitting_body_model(), test::standin_measure, test::standin_measure);
      ADD_FAILURE() << "no error";
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find(out), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(io::read_file_bytes(plain), "not a folder");
  EXPECT_TRUE(dir.others({"plain"}).empty());
}

// The same through the C API: MNK_EIO, and the message names the path.
TEST(PopulationCrashSafety, CApiReportsEioWithThePath) {
  TempDir dir;
  const std::string plain = dir.file("plain");
  io::write_file_bytes(plain, "x");
  const std::string out = plain + "/p.mnkp";
  mnk_population_options opts = MNK_POPULATION_OPTIONS_INIT;
  opts.limit = 1;
  EXPECT_EQ(mnk_population_build(nullptr, test::shared_dir().c_str(), out.c_str(), &opts), MNK_EIO);
  EXPECT_NE(std::string(mnk_error_last()->message).find(out), std::string::npos) << mnk_error_last()->message;

  const std::string full = dir.file("full.mnkp");
  test::fitting_body_model();
  const int status = in_child([&] {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &lim);
    const int rc = mnk_population_build(nullptr, test::shared_dir().c_str(), full.c_str(), &opts);
    const std::string m = mnk_error_last()->message;
    return rc == MNK_EIO && m.find(full) != std::string::npos ? 0 : 1;
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_TRUE(dir.others({"plain"}).empty());
}

}  // namespace
}  // namespace mnk::population
