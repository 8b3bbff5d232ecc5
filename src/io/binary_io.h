// Fixed-size little/big endian values, independent of the host's byte order: a value is
// assembled byte by byte into an unsigned integer of the same size and then bit-copied.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>

namespace mnk::io {

namespace detail {
template <std::size_t N> struct UintOfSize;
template <> struct UintOfSize<1> { using type = uint8_t; };
template <> struct UintOfSize<2> { using type = uint16_t; };
template <> struct UintOfSize<4> { using type = uint32_t; };
template <> struct UintOfSize<8> { using type = uint64_t; };
}  // namespace detail

// Reads a T stored at p (sizeof(T) bytes, the caller has checked they exist).
template <class T>
T load_value(const char* p, bool big_endian) {
  static_assert(std::is_trivially_copyable_v<T>);
  using U = typename detail::UintOfSize<sizeof(T)>::type;
  U u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i) {
    const auto byte = static_cast<unsigned char>(p[big_endian ? i : sizeof(T) - 1 - i]);
    u = static_cast<U>((static_cast<uint64_t>(u) << 8) | byte);
  }
  T v;
  std::memcpy(&v, &u, sizeof v);
  return v;
}

template <class T>
void append_value(std::string& out, T v, bool big_endian) {
  static_assert(std::is_trivially_copyable_v<T>);
  using U = typename detail::UintOfSize<sizeof(T)>::type;
  U u;
  std::memcpy(&u, &v, sizeof u);
  char bytes[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i)
    bytes[big_endian ? sizeof(T) - 1 - i : i] = static_cast<char>((static_cast<uint64_t>(u) >> (8 * i)) & 0xff);
  out.append(bytes, sizeof bytes);
}

}  // namespace mnk::io
