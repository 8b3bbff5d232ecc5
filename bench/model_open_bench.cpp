// The first open of a shape model in a fresh process (issue 20: <= 50 ms CPU in 9 of 10 runs,
// resident memory after the open reported). A benchmark loop in one process measures warm
// opens, whose heap the allocator already holds; a CAD host opens its model once, so each run
// here is a new process that opens the model once (`load_shape_model(ModelFile::open(...))`:
// every checksum checked, the shape model loaded), then makes a synthesizer and one body, so
// that work an open defers to the first use shows up beside it.
//
//   build/bench/model_open_bench [--processes N] [--model FILE] [--baseline OTHER_BINARY]
//
// With --baseline (a model_open_bench built from another revision, e.g. main's), the runs of
// the two binaries alternate, their order swapped every round, so that drift of the shared
// machine hits both alike. Printed per binary: every run, then the median and the 9-of-10
// figure (the value 9 of 10 runs stay at or below: the ceil(0.9 n)-th smallest) of the open's
// CPU time (user + system), and the medians of the other columns, and the XXH64 of the body's
// coordinates (equal hashes: bit-identical bodies). `--once` is one run (what the driver starts). Default model: MANIKIN_MODEL, else the committed models/default.mnk.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "model/model_file.h"
#include "model/model_store.h"
#include "model/xxhash64.h"
#include "resident_memory.h"
#include "synth/synthesizer.h"

extern char** environ;

namespace {

using namespace mnk;

double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double wall_ms() {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

long minor_faults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// The columns of one run, in print order.
const char* const kColumns[] = {"open_cpu_ms",  "open_wall_ms",  "open_faults",    "rss_before_MiB",
                                "rss_open_MiB", "hwm_open_MiB",  "body_cpu_ms",    "body_faults",
                                "rss_body_MiB", "hwm_body_MiB"};

// One open in this process, printed as "column=value ..." on one line.
int run_once(const std::string& path) {
  const double rss_before = bench::vm_rss_mb();
  const long f0 = minor_faults();
  const double c0 = cpu_ms(), w0 = wall_ms();
  std::shared_ptr<const model::ShapeModel> m = model::load_shape_model(model::ModelFile::open(path));
  const double c1 = cpu_ms(), w1 = wall_ms();
  const long f1 = minor_faults();
  const double rss_open = bench::vm_rss_mb(), hwm_open = bench::vm_hwm_mb();

  // The first body: the synthesizer's set-up and one IIC body of a woman from 4 items.
  synth::Synthesizer s(m);
  synth::Request r;
  r.gender = model::Gender::Female;
  r.items = {{"age", 34}, {"stature", 1640}, {"hip_circumference", 1010}, {"weight", 64}};
  const synth::Result body = s.synthesize(r);
  const double c2 = cpu_ms();
  const long f2 = minor_faults();
  if (body.V.rows() == 0) return 1;
  std::printf("open_cpu_ms=%.2f open_wall_ms=%.2f open_faults=%ld rss_before_MiB=%.1f rss_open_MiB=%.1f "
              "hwm_open_MiB=%.1f body_cpu_ms=%.2f body_faults=%ld rss_body_MiB=%.1f hwm_body_MiB=%.1f body_xxh64=%s\n",
              c1 - c0, w1 - w0, f1 - f0, rss_before, rss_open, hwm_open, c2 - c1, f2 - f1, bench::vm_rss_mb(),
              bench::vm_hwm_mb(),
              model::hex64(model::xxh64(body.V.data(), static_cast<std::size_t>(body.V.size()) * sizeof(double))).c_str());
  return 0;
}

// Runs `binary --once --model path` and parses its line; empty on failure.
struct Run {
  std::map<std::string, double> values;
  std::string body_hash;
};

Run spawn_once(const std::string& binary, const std::string& path) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<std::string> args = {binary, "--once", "--model", path};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while (rc == 0 && (n = read(fds[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<std::size_t>(n));
  close(fds[0]);
  int status = 0;
  if (rc != 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "model_open_bench: '%s --once' failed\n", binary.c_str());
    return {};
  }
  Run run;
  std::istringstream words(out);
  std::string word;
  while (words >> word) {
    const auto eq = word.find('=');
    if (eq == std::string::npos) continue;
    if (word.compare(0, eq, "body_xxh64") == 0) run.body_hash = word.substr(eq + 1);
    else run.values[word.substr(0, eq)] = std::atof(word.c_str() + eq + 1);
  }
  return run;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The value ceil(0.9 n) of the n runs stay at or below.
double nine_of_ten(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(std::ceil(0.9 * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(k, 1) - 1];
}

void summarize(const std::string& label, const std::vector<Run>& runs) {
  std::printf("\n%s: %zu fresh processes\n", label.c_str(), runs.size());
  std::printf("  open_cpu_ms per run:");
  for (const auto& r : runs) std::printf(" %.1f", r.values.at("open_cpu_ms"));
  std::vector<double> open;
  for (const auto& r : runs) open.push_back(r.values.at("open_cpu_ms"));
  std::printf("\n  open CPU: median %.1f ms, 9 of 10 runs <= %.1f ms\n", median(open), nine_of_ten(open));
  std::printf("  medians:");
  for (const char* c : kColumns) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.values.at(c));
    std::printf(" %s=%.1f", c, median(v));
  }
  std::printf("\n  body XXH64:");
  std::vector<std::string> hashes;
  for (const auto& r : runs)
    if (std::find(hashes.begin(), hashes.end(), r.body_hash) == hashes.end()) hashes.push_back(r.body_hash);
  for (const auto& h : hashes) std::printf(" %s", h.c_str());
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("MANIKIN_MODEL");
  std::string path = env && *env ? env : std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  std::string baseline;
  int processes = 10;
  bool once = false;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--once") {
      once = true;
    } else if (i + 1 < argc && k == "--model") {
      path = argv[++i];
    } else if (i + 1 < argc && k == "--baseline") {
      baseline = argv[++i];
    } else if (i + 1 < argc && k == "--processes") {
      processes = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: model_open_bench [--processes N] [--model FILE] [--baseline OTHER_BINARY] | --once\n");
      return 2;
    }
  }
  if (once) {
    try {
      return run_once(path);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "model_open_bench: %s\n", e.what());
      return 1;
    }
  }
  if (processes < 1) return 2;
  char self[4096];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof self - 1);
  if (len <= 0) return 1;
  self[len] = '\0';
  std::vector<std::string> binaries = {self};
  if (!baseline.empty()) binaries.push_back(baseline);
  std::vector<std::vector<Run>> runs(binaries.size());
  for (int round = 0; round < processes; ++round)
    for (std::size_t j = 0; j < binaries.size(); ++j) {
      const std::size_t b = round % 2 ? binaries.size() - 1 - j : j;
      auto r = spawn_once(binaries[b], path);
      if (r.values.size() < std::size(kColumns)) return 1;
      std::printf("%-9s run %2d:", b ? "baseline" : "this", round + 1);
      for (const char* c : kColumns) std::printf(" %s=%.1f", c, r.values.at(c));
      std::printf(" body_xxh64=%s\n", r.body_hash.c_str());
      runs[b].push_back(std::move(r));
    }
  summarize(std::string("this (") + self + ")", runs[0]);
  if (!baseline.empty()) summarize("baseline (" + baseline + ")", runs[1]);
  return 0;
}
