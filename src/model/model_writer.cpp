#include "model/model_writer.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/model_file.h"
#include "model/xxhash64.h"

namespace mnk::model {

namespace {

template <class T>
void store(std::string& out, std::size_t at, T v) {
  std::memcpy(&out[at], &v, sizeof v);
}

void check_name(const std::string& name) {
  if (name.empty()) throw InvalidInputError("a model section needs a name");
  if (name.size() > kMaxNameLength)
    throw InvalidInputError("model section name '" + name + "' has " + std::to_string(name.size()) +
                            " bytes; at most " + std::to_string(kMaxNameLength) + " fit");
  for (char c : name)
    if (c < 0x21 || c > 0x7E)
      throw InvalidInputError("model section name '" + name + "' may hold printable ASCII only (no spaces)");
}

}  // namespace

bool ModelWriter::contains(std::string_view name) const noexcept {
  return std::any_of(sections_.begin(), sections_.end(), [&](const SectionData& s) { return s.name == name; });
}

void ModelWriter::add_checked(SectionData s) {
  check_name(s.name);
  if (contains(s.name)) throw InvalidInputError("model section '" + s.name + "' was already added");
  if (s.dims.size() > kMaxRank)
    throw InvalidInputError("model section '" + s.name + "' has rank " + std::to_string(s.dims.size()) +
                            "; at most " + std::to_string(kMaxRank) + " is supported");
  if (dtype_known(s.dtype)) {
    const DType t = static_cast<DType>(s.dtype);
    std::uint64_t expected = 0;
    if (t == DType::Bytes || t == DType::Text || t == DType::KeyValue) {
      if (!s.dims.empty())
        throw InvalidInputError("model section '" + s.name + "': a " + dtype_name(s.dtype) + " section has no shape");
    } else if (!dtype_payload_size(t, static_cast<std::uint16_t>(s.dims.size()), s.dims.data(), &expected) ||
               expected != s.payload.size()) {
      throw InvalidInputError("model section '" + s.name + "': " + std::to_string(s.payload.size()) +
                              " bytes do not fit the type " + dtype_name(s.dtype) + " and its shape");
    }
  }
  sections_.push_back(std::move(s));
}

void ModelWriter::add(std::string name, DType type, std::vector<std::uint64_t> dims, std::string payload) {
  SectionData s;
  s.name = std::move(name);
  s.dtype = static_cast<std::uint16_t>(type);
  s.dims = std::move(dims);
  s.payload = std::move(payload);
  add_checked(std::move(s));
}

void ModelWriter::add_copy(const ModelFile& file, std::size_t index) {
  const std::string_view bytes = file.payload(index);  // verifies the checksum
  const SectionInfo& info = file.sections()[index];
  SectionData s;
  s.name = info.name;
  s.dtype = info.dtype;
  s.flags = info.flags;
  s.dims.assign(info.dims.begin(), info.dims.begin() + info.rank);
  s.payload.assign(bytes.data(), bytes.size());
  add_checked(std::move(s));
}

ModelWriter ModelWriter::copy_of(const ModelFile& file) {
  ModelWriter w;
  for (std::size_t i = 0; i < file.sections().size(); ++i) w.add_copy(file, i);
  return w;
}

std::string ModelWriter::serialize() const {
  if (sections_.size() > UINT32_MAX) throw InvalidInputError("a model file holds at most 2^32 - 1 sections");
  const std::uint64_t table_offset = kHeaderSize;
  const std::uint64_t table_bytes = static_cast<std::uint64_t>(sections_.size()) * kEntrySize;
  std::vector<std::uint64_t> offsets(sections_.size());
  std::uint64_t end = align_up(table_offset + table_bytes);
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    offsets[i] = end;
    end = align_up(end + sections_[i].payload.size());
  }
  // The file ends right after the last payload: no trailing padding.
  const std::uint64_t file_size =
      sections_.empty() ? table_offset + table_bytes : offsets.back() + sections_.back().payload.size();

  std::string out(static_cast<std::size_t>(file_size), '\0');  // zero padding everywhere
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    const SectionData& s = sections_[i];
    const std::size_t e = static_cast<std::size_t>(table_offset + i * kEntrySize);
    std::memcpy(&out[e + entry_at::kName], s.name.data(), s.name.size());
    store<std::uint64_t>(out, e + entry_at::kOffset, offsets[i]);
    store<std::uint64_t>(out, e + entry_at::kSize, s.payload.size());
    store<std::uint64_t>(out, e + entry_at::kHash, xxh64(s.payload.data(), s.payload.size()));
    store<std::uint16_t>(out, e + entry_at::kDType, s.dtype);
    store<std::uint16_t>(out, e + entry_at::kRank, static_cast<std::uint16_t>(s.dims.size()));
    store<std::uint32_t>(out, e + entry_at::kFlags, s.flags);
    for (std::size_t k = 0; k < s.dims.size(); ++k) store<std::uint64_t>(out, e + entry_at::kDims + 8 * k, s.dims[k]);
    if (!s.payload.empty()) std::memcpy(&out[static_cast<std::size_t>(offsets[i])], s.payload.data(), s.payload.size());
  }

  std::memcpy(&out[header_at::kMagic], kMagic, sizeof kMagic);
  store<std::uint16_t>(out, header_at::kMajor, kFormatMajor);
  store<std::uint16_t>(out, header_at::kMinor, kFormatMinor);
  store<std::uint32_t>(out, header_at::kFlags, 0);
  store<std::uint32_t>(out, header_at::kHeaderSize, static_cast<std::uint32_t>(kHeaderSize));
  store<std::uint32_t>(out, header_at::kEntrySize, static_cast<std::uint32_t>(kEntrySize));
  store<std::uint32_t>(out, header_at::kSectionCount, static_cast<std::uint32_t>(sections_.size()));
  store<std::uint64_t>(out, header_at::kTableOffset, table_offset);
  store<std::uint64_t>(out, header_at::kFileSize, file_size);
  store<std::uint64_t>(out, header_at::kTableHash, xxh64(out.data() + table_offset, static_cast<std::size_t>(table_bytes)));
  store<std::uint64_t>(out, kHeaderSize - 8, xxh64(out.data(), kHeaderSize - 8));
  return out;
}

void ModelWriter::write(const std::string& path) const {
  // Atomic (temporary file, fsync, rename): a failed or killed build leaves the old model or none.
  io::write_file_bytes(path, serialize());
}

}  // namespace mnk::model
