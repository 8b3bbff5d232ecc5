#include "model/model_format.h"

namespace mnk::model {

std::size_t dtype_element_size(DType t) noexcept {
  switch (t) {
    case DType::U8:
    case DType::I8: return 1;
    case DType::U16:
    case DType::I16:
    case DType::F16: return 2;
    case DType::U32:
    case DType::I32:
    case DType::F32: return 4;
    case DType::U64:
    case DType::I64:
    case DType::F64: return 8;
    default: return 0;
  }
}

const char* dtype_static_name(std::uint16_t t) noexcept {
  static const char* const kNames[kDTypeCount] = {"bytes", "u8",  "i8",  "u16",  "i16",
                                                  "u32",   "i32", "u64", "i64",  "f16",
                                                  "f32",   "f64", "text", "key-value", "q16"};
  return dtype_known(t) ? kNames[t] : nullptr;
}

std::string dtype_name(std::uint16_t t) {
  if (const char* name = dtype_static_name(t)) return name;
  return "type " + std::to_string(t);
}

namespace {
bool mul_overflows(std::uint64_t a, std::uint64_t b, std::uint64_t* out) {
  return __builtin_mul_overflow(a, b, out);
}
}  // namespace

bool dtype_payload_size(DType t, std::uint16_t rank, const std::uint64_t* dims, std::uint64_t* size) noexcept {
  std::uint64_t count = 1;
  for (std::uint16_t i = 0; i < rank; ++i)
    if (mul_overflows(count, dims[i], &count)) return false;
  if (t == DType::Q16) {
    if (rank != 2) return false;
    std::uint64_t params, codes;
    if (mul_overflows(dims[0], 8, &params) || mul_overflows(count, 2, &codes)) return false;
    return !__builtin_add_overflow(params, codes, size);
  }
  const std::size_t es = dtype_element_size(t);
  if (es == 0) return false;
  return !mul_overflows(count, es, size);
}

}  // namespace mnk::model
