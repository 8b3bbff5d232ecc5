#include "model/model_sections.h"

#include <cstdint>
#include <cstring>

#include "core/error.h"
#include "model/float16.h"
#include "model/quantize16.h"

namespace mnk::model {

namespace {

std::string section_where(const ModelFile& file, const SectionInfo& s) {
  return "model file '" + file.name() + "': section '" + s.name + "'";
}

void append_u32(std::string& out, std::uint32_t v) {
  char b[4];
  std::memcpy(b, &v, 4);
  out.append(b, 4);
}

void check_string(const std::string& what, std::string_view s) {
  const std::size_t bad = find_bad_utf8(s);
  if (bad != std::string_view::npos)
    throw InvalidInputError(what + ": byte " + std::to_string(bad) + " is a NUL or not valid UTF-8");
}

}  // namespace

std::size_t element_count(const std::vector<std::uint64_t>& dims, std::size_t element_size) {
  std::uint64_t n = 1, bytes = 0;
  for (auto d : dims)
    if (__builtin_mul_overflow(n, d, &n)) throw InvalidInputError("array shape overflows 64 bits");
  if (__builtin_mul_overflow(n, static_cast<std::uint64_t>(element_size), &bytes) || bytes > SIZE_MAX)
    throw InvalidInputError("array of " + std::to_string(n) + " elements does not fit in memory");
  return static_cast<std::size_t>(n);
}

std::size_t find_bad_utf8(std::string_view s) noexcept {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = p[i];
    if (c == 0) return i;
    if (c < 0x80) {
      ++i;
      continue;
    }
    std::size_t len;
    std::uint32_t cp;
    if ((c & 0xE0) == 0xC0) { len = 2; cp = c & 0x1Fu; }
    else if ((c & 0xF0) == 0xE0) { len = 3; cp = c & 0x0Fu; }
    else if ((c & 0xF8) == 0xF0) { len = 4; cp = c & 0x07u; }
    else return i;
    if (n - i < len) return i;
    for (std::size_t k = 1; k < len; ++k) {
      if ((p[i + k] & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (p[i + k] & 0x3Fu);
    }
    // Overlong forms, surrogates and values past U+10FFFF are not UTF-8.
    static const std::uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += len;
  }
  return std::string_view::npos;
}

void require_type(const ModelFile& file, const SectionInfo& s, DType type, int rank) {
  if (s.dtype != static_cast<std::uint16_t>(type))
    throw FormatError(section_where(file, s) + " holds " + dtype_name(s.dtype) + " data, " +
                      dtype_name(static_cast<std::uint16_t>(type)) + " was expected");
  if (rank >= 0 && s.rank != rank)
    throw FormatError(section_where(file, s) + " has shape " + s.shape_string() + " (rank " + std::to_string(s.rank) +
                      "), rank " + std::to_string(rank) + " was expected");
}

namespace {

std::uint64_t element_count(const SectionInfo& s) {
  std::uint64_t count = 1;
  for (std::uint16_t k = 0; k < s.rank; ++k) count *= s.dims[k];  // validated at open: no overflow
  return count;
}

// Decodes section `s` (element_count(s) values) into out.
void decode_floats(const ModelFile& file, const SectionInfo& s, std::string_view bytes, float* out) {
  const std::uint64_t count = element_count(s);
  switch (s.known_type() ? s.type() : DType::Bytes) {
    case DType::F32:
      if (count) std::memcpy(out, bytes.data(), bytes.size());
      return;
    case DType::F16:
      decode_float16_array(reinterpret_cast<const std::uint16_t*>(bytes.data()), static_cast<std::size_t>(count), out);
      return;
    case DType::Q16: {
      const auto rows = static_cast<std::size_t>(s.dims[0]);
      const auto cols = static_cast<std::size_t>(s.dims[1]);
      // Parameters first (8 bytes a row), then the codes, which stay 2-byte aligned.
      std::vector<Quant16Row> params(rows);
      if (rows) std::memcpy(params.data(), bytes.data(), rows * sizeof(Quant16Row));
      const auto* codes = reinterpret_cast<const std::int16_t*>(bytes.data() + rows * sizeof(Quant16Row));
      dequantize16(params.data(), codes, rows, cols, out);
      return;
    }
    default:
      throw FormatError(section_where(file, s) + " holds " + dtype_name(s.dtype) +
                        " data, which does not decode to float32 (f32, f16 or q16 expected)");
  }
}

}  // namespace

std::vector<float> read_floats(const ModelFile& file, std::string_view name, std::vector<std::uint64_t>* dims) {
  const SectionInfo& s = file.section(name);
  if (dims) dims->assign(s.dims.begin(), s.dims.begin() + s.rank);
  std::vector<float> out(static_cast<std::size_t>(element_count(s)));
  decode_floats(file, s, file.payload(name), out.data());
  return out;
}

Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> read_float_matrix(const ModelFile& file,
                                                                                         std::string_view name) {
  const SectionInfo& s = file.section(name);
  if (s.rank != 2)
    throw FormatError(section_where(file, s) + " has shape " + s.shape_string() + ", a matrix (rank 2) was expected");
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(static_cast<Eigen::Index>(s.dims[0]),
                                                                             static_cast<Eigen::Index>(s.dims[1]));
  decode_floats(file, s, file.payload(name), out.data());
  return out;
}

std::string_view read_text(const ModelFile& file, std::string_view name) {
  const SectionInfo& s = file.section(name);
  require_type(file, s, DType::Text);
  const std::string_view text = file.payload(name);
  const std::size_t bad = find_bad_utf8(text);
  if (bad != std::string_view::npos)
    throw ParseError(section_where(file, s) + ": byte " + std::to_string(bad) + " is a NUL or not valid UTF-8");
  return text;
}

std::vector<std::pair<std::string, std::string>> parse_key_values(std::string_view payload, std::string_view section) {
  const std::string at(section);
  std::size_t pos = 0;
  auto take_u32 = [&](const char* what) {
    if (payload.size() - pos < 4)
      throw ParseError(at + ": byte " + std::to_string(pos) + ": the " + what + " runs past the end (" +
                       std::to_string(payload.size()) + " bytes)");
    std::uint32_t v;
    std::memcpy(&v, payload.data() + pos, 4);
    pos += 4;
    return v;
  };
  auto take_string = [&](const char* what) {
    const std::size_t start = pos;
    const std::uint32_t len = take_u32(what);
    if (payload.size() - pos < len)
      throw ParseError(at + ": byte " + std::to_string(start) + ": a " + what + " of " + std::to_string(len) +
                       " bytes runs past the end (" + std::to_string(payload.size()) + " bytes)");
    std::string_view s = payload.substr(pos, len);
    const std::size_t bad = find_bad_utf8(s);
    if (bad != std::string_view::npos)
      throw ParseError(at + ": byte " + std::to_string(pos + bad) + ": a NUL or invalid UTF-8 in a " + what);
    pos += len;
    return std::string(s);
  };
  const std::uint32_t count = take_u32("pair count");
  // Each pair takes at least 8 bytes: a count beyond that cannot be honest.
  if (count > (payload.size() - pos) / 8)
    throw ParseError(at + ": " + std::to_string(count) + " pairs cannot fit in " + std::to_string(payload.size()) + " bytes");
  std::vector<std::pair<std::string, std::string>> pairs;
  pairs.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const std::size_t key_at = pos;
    std::string key = take_string("key");
    if (key.empty()) throw ParseError(at + ": byte " + std::to_string(key_at) + ": an empty key");
    if (!pairs.empty() && !(pairs.back().first < key))
      throw ParseError(at + ": byte " + std::to_string(key_at) + ": key '" + key +
                       "' is not after the previous key '" + pairs.back().first + "' (keys are sorted and unique)");
    std::string value = take_string("value");
    pairs.emplace_back(std::move(key), std::move(value));
  }
  if (pos != payload.size())
    throw ParseError(at + ": " + std::to_string(payload.size() - pos) + " bytes follow the last pair");
  return pairs;
}

std::vector<std::pair<std::string, std::string>> read_key_values(const ModelFile& file, std::string_view name) {
  const SectionInfo& s = file.section(name);
  require_type(file, s, DType::KeyValue);
  return parse_key_values(file.payload(name), section_where(file, s));
}

void add_float16(ModelWriter& w, std::string name, const float* data, std::vector<std::uint64_t> dims) {
  const std::size_t n = element_count(dims, 2);
  std::string bytes(n * 2, '\0');
  encode_float16_array(data, n, reinterpret_cast<std::uint16_t*>(bytes.data()));
  w.add(std::move(name), DType::F16, std::move(dims), std::move(bytes));
}

void add_quant16(ModelWriter& w, std::string name, const float* data, std::uint64_t rows, std::uint64_t cols) {
  const std::size_t n = element_count({rows, cols}, 2);
  const auto r = static_cast<std::size_t>(rows);
  std::vector<Quant16Row> params(r);
  std::vector<std::int16_t> codes(n);
  quantize16(data, r, static_cast<std::size_t>(cols), params.data(), codes.data());
  std::string bytes(r * sizeof(Quant16Row) + n * 2, '\0');
  static_assert(sizeof(Quant16Row) == 8, "a q16 row header is two float32");
  if (r) std::memcpy(bytes.data(), params.data(), r * sizeof(Quant16Row));
  if (n) std::memcpy(bytes.data() + r * sizeof(Quant16Row), codes.data(), n * 2);
  w.add(std::move(name), DType::Q16, {rows, cols}, std::move(bytes));
}

void add_text(ModelWriter& w, std::string name, std::string_view text) {
  check_string("text section '" + name + "'", text);
  w.add(std::move(name), DType::Text, {}, std::string(text));
}

void add_key_values(ModelWriter& w, std::string name, const std::map<std::string, std::string>& pairs) {
  if (pairs.size() > UINT32_MAX) throw InvalidInputError("too many key-value pairs");
  std::string out;
  append_u32(out, static_cast<std::uint32_t>(pairs.size()));
  for (const auto& [key, value] : pairs) {  // std::map: ascending byte order, unique
    if (key.empty()) throw InvalidInputError("key-value section '" + name + "': an empty key");
    check_string("key-value section '" + name + "', key '" + key + "'", key);
    check_string("key-value section '" + name + "', value of '" + key + "'", value);
    if (key.size() > UINT32_MAX || value.size() > UINT32_MAX)
      throw InvalidInputError("key-value section '" + name + "': a key or value is longer than 4 GiB");
    append_u32(out, static_cast<std::uint32_t>(key.size()));
    out += key;
    append_u32(out, static_cast<std::uint32_t>(value.size()));
    out += value;
  }
  w.add(std::move(name), DType::KeyValue, {}, std::move(out));
}

}  // namespace mnk::model
