// CpuLap: each lap adds the thread's CPU time since the previous lap to its stage, so the
// stages of a pipeline add up to the time the thread spent between the first and the last lap.
#include <gtest/gtest.h>

#include <cmath>

#include "core/cpu_clock.h"

namespace mnk {
namespace {

double spin(double seconds) {  // busy work of at least `seconds` thread CPU time
  const double start = thread_cpu_seconds();
  double x = 1.0;
  while (thread_cpu_seconds() - start < seconds) x = std::sqrt(x + 1.0);
  return x;
}

TEST(CpuLap, LapsAddUpToTheThreadsTimeAndAccumulate) {
  const double before = thread_cpu_seconds();
  CpuLap lap;
  double first = 0, second = 0;
  EXPECT_GT(spin(0.02), 1.0);
  lap(first);
  EXPECT_GT(spin(0.01), 1.0);
  lap(second);
  EXPECT_GT(spin(0.01), 1.0);
  lap(second);  // a second lap into the same stage adds to it
  const double total = thread_cpu_seconds() - before;
  EXPECT_GE(first, 0.02);
  EXPECT_GE(second, 0.02);
  EXPECT_LE(first + second, total);
}

}  // namespace
}  // namespace mnk
