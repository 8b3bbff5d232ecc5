// CPU time of the calling thread, for per-stage timings that a loaded machine does not inflate
// the way wall time is (the other core's work does not count).
#pragma once

#include <ctime>

namespace mnk {

inline double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Successive stages of one thread: lap(stage) adds the CPU time since the previous lap (or the
// construction) to `stage`, so a pipeline reads the clock once per stage boundary.
class CpuLap {
 public:
  CpuLap() : last_(thread_cpu_seconds()) {}
  void operator()(double& stage) {
    const double now = thread_cpu_seconds();
    stage += now - last_;
    last_ = now;
  }

 private:
  double last_;
};

}  // namespace mnk
