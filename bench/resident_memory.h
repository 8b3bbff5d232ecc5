// Resident memory of this process, for benchmarks that report what opening a model costs.
#pragma once

#include <fstream>
#include <string>

namespace mnk::bench {

// VmRSS of /proc/self/status in MiB, or -1 when it cannot be read.
inline double vm_rss_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // reported in kB
  return -1.0;
}

}  // namespace mnk::bench
