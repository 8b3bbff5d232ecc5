// How the readers report malformed input: ParseError with "name:LINE: what" for text and
// "name: byte OFFSET: what" for binary data, plus the size checks every reader runs before it
// allocates memory for a count read from the file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/error.h"

namespace mnk::io {

[[noreturn]] inline void fail_at_line(std::string_view name, std::size_t line, const std::string& what) {
  throw ParseError(std::string(name) + ":" + std::to_string(line) + ": " + what);
}

[[noreturn]] inline void fail_at_byte(std::string_view name, std::size_t offset, const std::string& what) {
  throw ParseError(std::string(name) + ": byte " + std::to_string(offset) + ": " + what);
}

// Vertices are addressed by int32 corner indices, so a mesh holds at most INT32_MAX of them
// (and, to match mnk_mesh_new, at most INT32_MAX triangles).
constexpr uint64_t kMaxMeshElements = INT32_MAX;

// The number of bytes `count` elements of at least `min_bytes_each` bytes need, saturated at
// UINT64_MAX, so that a header announcing 10^12 elements can be refused before any allocation.
inline uint64_t min_bytes_for(uint64_t count, uint64_t min_bytes_each) {
  if (min_bytes_each != 0 && count > UINT64_MAX / min_bytes_each) return UINT64_MAX;
  return count * min_bytes_each;
}

inline uint64_t saturating_add(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }

}  // namespace mnk::io
