// On-disk layout of a manikin model file (docs/model-format.md is the normative description).
// Every integer is little endian; every section starts at a multiple of kAlignment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace mnk::model {

inline constexpr char kMagic[8] = {'M', 'N', 'K', 'M', 'O', 'D', 'E', 'L'};
inline constexpr std::uint16_t kFormatMajor = 1;
inline constexpr std::uint16_t kFormatMinor = 0;

inline constexpr std::size_t kAlignment = 64;     // section offsets; a cache line, >= any element
inline constexpr std::size_t kHeaderSize = 64;    // as written by this version
inline constexpr std::size_t kEntrySize = 128;    // section-table entry, as written
inline constexpr std::size_t kNameCapacity = 64;  // name bytes in an entry, NUL padded
inline constexpr std::size_t kMaxNameLength = kNameCapacity - 1;
inline constexpr std::size_t kMaxRank = 4;

// Flag bits 0..15 (header and entry) are "must understand": a reader refuses a file that sets
// one it does not know. Bits 16..31 are advisory and ignored when unknown. 1.0 defines none.
inline constexpr std::uint32_t kRequiredFlagMask = 0x0000FFFFu;

// Byte offsets inside the header (format 1.x).
namespace header_at {
inline constexpr std::size_t kMagic = 0;         // char[8]
inline constexpr std::size_t kMajor = 8;         // u16
inline constexpr std::size_t kMinor = 10;        // u16
inline constexpr std::size_t kFlags = 12;        // u32
inline constexpr std::size_t kHeaderSize = 16;   // u32, >= 64, multiple of 8
inline constexpr std::size_t kEntrySize = 20;    // u32, >= 128, multiple of 8
inline constexpr std::size_t kSectionCount = 24; // u32
inline constexpr std::size_t kReserved = 28;     // u32, zero
inline constexpr std::size_t kTableOffset = 32;  // u64
inline constexpr std::size_t kFileSize = 40;     // u64
inline constexpr std::size_t kTableHash = 48;    // u64, XXH64 of the whole table
// The header checksum is the last 8 bytes of the header: XXH64 of all header bytes before it.
}  // namespace header_at

// Byte offsets inside a section-table entry (format 1.x).
namespace entry_at {
inline constexpr std::size_t kName = 0;      // char[64], printable ASCII, NUL padded
inline constexpr std::size_t kOffset = 64;   // u64, multiple of kAlignment
inline constexpr std::size_t kSize = 72;     // u64, payload bytes (padding excluded)
inline constexpr std::size_t kHash = 80;     // u64, XXH64 of the payload
inline constexpr std::size_t kDType = 88;    // u16
inline constexpr std::size_t kRank = 90;     // u16, 0..4
inline constexpr std::size_t kFlags = 92;    // u32
inline constexpr std::size_t kDims = 96;     // u64[4], unused ones zero
}  // namespace entry_at

// What a section holds. New types are appended in minor versions; a reader keeps sections of
// unknown type (it can list and copy them) but cannot decode them.
enum class DType : std::uint16_t {
  Bytes = 0,     // opaque bytes, rank 0
  U8 = 1,
  I8 = 2,
  U16 = 3,
  I16 = 4,
  U32 = 5,
  I32 = 6,
  U64 = 7,
  I64 = 8,
  F16 = 9,       // IEEE binary16
  F32 = 10,
  F64 = 11,
  Text = 12,     // UTF-8 text, no NUL, rank 0
  KeyValue = 13, // string pairs, see model_sections.h, rank 0
  Q16 = 14,      // rank 2 [rows, cols]: rows x {f32 offset, f32 step}, then rows*cols int16
};

inline constexpr std::uint16_t kDTypeCount = 15;

inline bool dtype_known(std::uint16_t t) { return t < kDTypeCount; }

// Bytes per element of an array type; 0 for Bytes, Text, KeyValue and Q16 (variable layout).
std::size_t dtype_element_size(DType t) noexcept;

// "f32", "i32", ..., or "type 23" for an unknown value.
std::string dtype_name(std::uint16_t t);
// The same as a static string; NULL for an unknown value.
const char* dtype_static_name(std::uint16_t t) noexcept;

// Payload size implied by type and shape, for types whose size follows from the shape; false
// for the variable-size types or when the product overflows 64 bits.
bool dtype_payload_size(DType t, std::uint16_t rank, const std::uint64_t* dims, std::uint64_t* size) noexcept;

inline constexpr std::uint64_t align_up(std::uint64_t x) {
  return (x + (kAlignment - 1)) & ~static_cast<std::uint64_t>(kAlignment - 1);
}

}  // namespace mnk::model
