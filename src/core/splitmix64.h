// A small deterministic generator for the library's pseudo-random choices (the evaluation's
// draws, ARPACK's starting vectors). It uses raw 64-bit engine output and its own mappings (no
// std:: distributions, whose results differ between standard libraries), so a seed gives the
// same numbers on every platform.
#pragma once

#include <cstdint>

namespace mnk {

// SplitMix64 (Steele, Lea, Flood 2014).
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform in [-0.5, 0.5), from the top 53 bits.
  double centered_unit() { return static_cast<double>(next() >> 11) / 9007199254740992.0 - 0.5; }
  // Uniform in [0, n), n >= 1, by rejection (no modulo bias).
  uint64_t below(uint64_t n) {
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do x = next(); while (x >= limit);
    return x % n;
  }

 private:
  uint64_t state_;
};

}  // namespace mnk
