// Resident memory of this process, for benchmarks that report what opening a model costs.
#pragma once

#include <fstream>
#include <string>

namespace mnk::bench {

// A "Vm...:" field of /proc/self/status ("VmRSS", "VmHWM") in MiB, or -1 when it cannot be read.
inline double vm_status_mb(const std::string& field) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string key = field + ":";
  while (std::getline(status, line))
    if (line.rfind(key, 0) == 0) return std::stod(line.substr(key.size())) / 1024.0;  // reported in kB
  return -1.0;
}

// VmRSS: the resident set now.
inline double vm_rss_mb() { return vm_status_mb("VmRSS"); }
// VmHWM: the largest resident set so far.
inline double vm_hwm_mb() { return vm_status_mb("VmHWM"); }

}  // namespace mnk::bench
