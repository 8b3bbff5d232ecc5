// libFuzzer target of the scan landmark CSV reader. It may only refuse input with an mnk::Error;
// what it accepts must have non-empty, unique, printable names within the length limit and
// finite coordinates, and no more rows than the limit.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>

#include "core/error.h"
#include "scan/landmark_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<mnk::scan::NamedPoint> points;
  try {
    points = mnk::scan::parse_landmark_csv(bytes, "fuzz");
  } catch (const mnk::Error&) {
    return 0;
  }
  if (points.size() > mnk::scan::kMaxLandmarkRows) std::abort();
  std::set<std::string> names;
  for (const auto& p : points) {
    if (p.name.empty() || p.name.size() > mnk::scan::kMaxLandmarkName) std::abort();
    for (const char c : p.name)
      if (static_cast<unsigned char>(c) < 0x21 || c == 0x7f) std::abort();
    if (!names.insert(p.name).second) std::abort();
    if (!p.position.allFinite()) std::abort();
  }
  return 0;
}
