// XXH64, the 64-bit xxHash of Yann Collet, written from the published algorithm description
// (xxhash_spec.md, "XXH64 algorithm description"). Used as the checksum of model-file sections:
// fast (several GB/s) and strong enough to catch any accidental corruption.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mnk::model {

std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed = 0) noexcept;

}  // namespace mnk::model
