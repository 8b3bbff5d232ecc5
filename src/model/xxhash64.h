// XXH64, the 64-bit xxHash, from libxxhash (Debian libxxhash-dev). The checksum of model-file
// sections and of the build inputs: fast (several GB/s) and strong enough to catch any
// accidental corruption. tests/model/xxhash64_test.cpp pins the reference vectors and checks that
// the committed default model still verifies.
#pragma once

#include <xxhash.h>

#include <cstddef>
#include <cstdint>

namespace mnk::model {

inline std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed = 0) noexcept {
  return XXH64(data, size, seed);
}

}  // namespace mnk::model
