// libFuzzer target of the MakeHuman .target reader. It may only refuse input with an mnk::Error;
// what it accepts must have strictly increasing indices below the limit and finite offsets.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/target_format.h"

namespace {
constexpr int64_t kVertexLimit = 19158;  // the MakeHuman base mesh
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  mnk::io::MorphTarget t;
  try {
    t = mnk::io::parse_target(bytes, "fuzz", kVertexLimit);
  } catch (const mnk::Error&) {
    return 0;
  }
  if (static_cast<std::size_t>(t.delta.rows()) != t.index.size()) std::abort();
  for (std::size_t k = 0; k < t.index.size(); ++k) {
    if (t.index[k] < 0 || t.index[k] >= kVertexLimit || (k > 0 && t.index[k] <= t.index[k - 1])) std::abort();
    if (!t.delta.row(static_cast<Eigen::Index>(k)).allFinite()) std::abort();
  }
  return 0;
}
