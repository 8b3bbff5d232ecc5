#include "population/float_codec.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>

#include "core/error.h"

namespace mnk::population {
namespace {

uint32_t bits(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}

float from_bits(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

uint32_t zigzag(uint32_t d) { return (d << 1) ^ static_cast<uint32_t>(-static_cast<int32_t>(d >> 31)); }
uint32_t unzigzag(uint32_t z) { return (z >> 1) ^ static_cast<uint32_t>(-static_cast<int32_t>(z & 1)); }

uint32_t predicted(const float* values, const float* reference, std::size_t i) {
  if (reference) return bits(reference[i]);
  return i == 0 ? 0u : bits(values[i - 1]);
}

}  // namespace

std::string encode_floats(const float* values, std::size_t n, const float* reference) {
  std::string planes(4 * n, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    const uint32_t z = zigzag(bits(values[i]) - predicted(values, reference, i));
    for (std::size_t b = 0; b < 4; ++b) planes[b * n + i] = static_cast<char>((z >> (8 * b)) & 0xFF);
  }
  uLongf size = compressBound(static_cast<uLong>(planes.size()));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(planes.data()),
                static_cast<uLong>(planes.size()), 6) != Z_OK)
    throw InternalError("zlib compress2 failed");
  out.resize(size);
  return out;
}

std::vector<float> decode_floats(std::string_view bytes, std::size_t n, const float* reference) {
  std::string planes(4 * n, '\0');
  uLongf size = static_cast<uLongf>(planes.size());
  const int rc = uncompress(reinterpret_cast<Bytef*>(planes.data()), &size,
                            reinterpret_cast<const Bytef*>(bytes.data()), static_cast<uLong>(bytes.size()));
  if (rc != Z_OK || size != planes.size())
    throw CorruptError("compressed vertex block does not decode to " + std::to_string(n) + " float32 values");
  std::vector<float> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    uint32_t z = 0;
    for (std::size_t b = 0; b < 4; ++b) z |= static_cast<uint32_t>(static_cast<unsigned char>(planes[b * n + i])) << (8 * b);
    out[i] = from_bits(unzigzag(z) + predicted(out.data(), reference, i));
  }
  return out;
}

}  // namespace mnk::population
