// Typed sections on top of the container: numeric arrays with shapes (used in place), float16
// and row-quantized int16 arrays (decoded to float32), UTF-8 text and key-value metadata.
//
// A section of the wrong type or shape is reported as FormatError naming the section, what it
// holds and what was asked for; malformed text or key-value payloads as ParseError with the byte
// offset inside the section.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "model/model_file.h"
#include "model/model_writer.h"

namespace mnk::model {

// The section every model carries for provenance (input hashes, build options, versions).
inline constexpr const char* kProvenanceSection = "provenance";

template <class T> struct dtype_of;
template <> struct dtype_of<std::uint8_t> { static constexpr DType value = DType::U8; };
template <> struct dtype_of<std::int8_t> { static constexpr DType value = DType::I8; };
template <> struct dtype_of<std::uint16_t> { static constexpr DType value = DType::U16; };
template <> struct dtype_of<std::int16_t> { static constexpr DType value = DType::I16; };
template <> struct dtype_of<std::uint32_t> { static constexpr DType value = DType::U32; };
template <> struct dtype_of<std::int32_t> { static constexpr DType value = DType::I32; };
template <> struct dtype_of<std::uint64_t> { static constexpr DType value = DType::U64; };
template <> struct dtype_of<std::int64_t> { static constexpr DType value = DType::I64; };
template <> struct dtype_of<float> { static constexpr DType value = DType::F32; };
template <> struct dtype_of<double> { static constexpr DType value = DType::F64; };

// A typed array in place in the file (valid while the ModelFile lives).
template <class T>
struct ArrayView {
  const T* data = nullptr;
  std::vector<std::uint64_t> dims;
  std::size_t size() const {
    std::size_t n = 1;
    for (auto d : dims) n *= static_cast<std::size_t>(d);
    return n;
  }
};

template <class T>
using RowMajorMap = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>;

// --- reading ---------------------------------------------------------------------------------

// Throws FormatError unless the section holds `type` data (and, when rank >= 0, of that rank).
void require_type(const ModelFile& file, const SectionInfo& s, DType type, int rank = -1);

template <class T>
ArrayView<T> array_view(const ModelFile& file, std::string_view name) {
  const SectionInfo& s = file.section(name);
  require_type(file, s, dtype_of<T>::value);
  ArrayView<T> v;
  v.data = reinterpret_cast<const T*>(file.payload(name).data());  // 64-byte aligned
  v.dims.assign(s.dims.begin(), s.dims.begin() + s.rank);
  return v;
}

// A rank-2 section as a row-major matrix, in place.
template <class T>
RowMajorMap<T> matrix_view(const ModelFile& file, std::string_view name) {
  const SectionInfo& s = file.section(name);
  require_type(file, s, dtype_of<T>::value, 2);
  const T* p = reinterpret_cast<const T*>(file.payload(name).data());
  return RowMajorMap<T>(p, static_cast<Eigen::Index>(s.dims[0]), static_cast<Eigen::Index>(s.dims[1]));
}

// The values of an f32, f16 or q16 section as float32 (a copy; f32 is copied as is), with its
// shape in *dims when dims is not NULL.
std::vector<float> read_floats(const ModelFile& file, std::string_view name, std::vector<std::uint64_t>* dims = nullptr);
// The same for a matrix (rank 2) section, decoded straight into the matrix: no intermediate
// copy, which matters for the tens of MB of a sample basis.
Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> read_float_matrix(const ModelFile& file,
                                                                                         std::string_view name);

// A text section (valid UTF-8, no NUL).
std::string_view read_text(const ModelFile& file, std::string_view name);

// A key-value section, keys in ascending byte order.
std::vector<std::pair<std::string, std::string>> read_key_values(const ModelFile& file, std::string_view name);
// The same, from a payload (the C API and fuzzers use it); `context` ("model file 'x': section
// 'y'") starts every message.
std::vector<std::pair<std::string, std::string>> parse_key_values(std::string_view payload, std::string_view context);

// --- writing ---------------------------------------------------------------------------------

// The number of elements of a shape; InvalidInputError when it overflows.
std::size_t element_count(const std::vector<std::uint64_t>& dims, std::size_t element_size = 1);

template <class T>
void add_array(ModelWriter& w, std::string name, const T* data, std::vector<std::uint64_t> dims) {
  const std::size_t n = element_count(dims, sizeof(T));
  std::string bytes(reinterpret_cast<const char*>(data), n * sizeof(T));
  w.add(std::move(name), dtype_of<T>::value, std::move(dims), std::move(bytes));
}

// Any Eigen matrix, stored row-major as [rows, cols].
template <class Derived>
void add_matrix(ModelWriter& w, std::string name, const Eigen::DenseBase<Derived>& m) {
  using T = typename Derived::Scalar;
  const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = m;
  add_array<T>(w, std::move(name), rm.data(),
               {static_cast<std::uint64_t>(rm.rows()), static_cast<std::uint64_t>(rm.cols())});
}

// float32 values stored as float16 (see float16.h for the error bound and the errors thrown).
void add_float16(ModelWriter& w, std::string name, const float* data, std::vector<std::uint64_t> dims);

// rows x cols float32 values stored row-quantized to int16 (see quantize16.h).
void add_quant16(ModelWriter& w, std::string name, const float* data, std::uint64_t rows, std::uint64_t cols);

// Throws InvalidInputError for text that is not UTF-8 or holds a NUL.
void add_text(ModelWriter& w, std::string name, std::string_view text);

// Keys non-empty; keys and values UTF-8 without NUL (InvalidInputError otherwise).
void add_key_values(ModelWriter& w, std::string name, const std::map<std::string, std::string>& pairs);

// Byte offset of the first invalid UTF-8 sequence or NUL in s, or npos when s is clean.
std::size_t find_bad_utf8(std::string_view s) noexcept;

}  // namespace mnk::model
