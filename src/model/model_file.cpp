#include "model/model_file.h"

#include <algorithm>
#include <cstring>
#include <utility>

#include "core/error.h"
#include "model/xxhash64.h"

namespace mnk::model {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "model files are little endian and used in place: a big-endian host needs byte swapping");

namespace {

template <class T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::string range_string(std::uint64_t begin, std::uint64_t end) {
  return "bytes " + std::to_string(begin) + ".." + std::to_string(end);
}

std::string version_string(unsigned major, unsigned minor) {
  return std::to_string(major) + "." + std::to_string(minor);
}

std::string quoted_prefix(const unsigned char* p, std::size_t n) {
  std::string s = "\"";
  static const char* const kHex = "0123456789abcdef";
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = p[i];
    if (c >= 0x20 && c < 0x7F && c != '"' && c != '\\') {
      s += static_cast<char>(c);
    } else {
      s += "\\x";
      s += kHex[c >> 4];
      s += kHex[c & 15];
    }
  }
  return s + "\"";
}

// A byte range of the file that must not overlap another one.
struct Extent {
  std::uint64_t begin, end;
  std::string what;
};

}  // namespace

std::string hex64(std::uint64_t v) {
  static const char* const kHex = "0123456789abcdef";
  std::string s = "0x0000000000000000";
  for (int i = 0; i < 16; ++i) s[17 - i] = kHex[(v >> (4 * i)) & 15];
  return s;
}

std::string SectionInfo::shape_string() const {
  std::string s = "[";
  for (std::uint16_t i = 0; i < rank && i < kMaxRank; ++i) s += (i ? ", " : "") + std::to_string(dims[i]);
  return s + "]";
}

std::string ModelFile::where() const { return "model file '" + name_ + "'"; }

ModelFile ModelFile::open(const std::string& path, const OpenOptions& options) {
  return parse(FileBytes::open(path, options.backing, options.verify == Verify::OnOpen), path,
               options.verify);
}

ModelFile ModelFile::parse(FileBytes bytes, std::string name, Verify verify) {
  ModelFile m;
  m.bytes_ = std::make_shared<const FileBytes>(std::move(bytes));
  m.name_ = std::move(name);
  const unsigned char* d = m.bytes_->data();
  const std::uint64_t size = m.bytes_->size();
  const std::string at = m.where();
  auto corrupt = [&](const std::string& what) { return CorruptError(at + ": " + what); };

  // 1. Magic and major version: the only fields every format version keeps in place.
  const std::size_t magic_seen = static_cast<std::size_t>(std::min<std::uint64_t>(size, sizeof kMagic));
  if (size == 0) throw corrupt("truncated: the file is empty");
  if (std::memcmp(d, kMagic, magic_seen) != 0)
    throw FormatError(at + " is not a manikin model file: it starts with " + quoted_prefix(d, magic_seen) +
                      ", a model file starts with \"MNKMODEL\"");
  if (size < kHeaderSize)
    throw corrupt("truncated: the file has " + std::to_string(size) + " bytes, its header alone needs " +
                  std::to_string(kHeaderSize));
  m.major_ = load<std::uint16_t>(d + header_at::kMajor);
  m.minor_ = load<std::uint16_t>(d + header_at::kMinor);
  if (m.major_ == 0) throw corrupt("format version " + version_string(m.major_, m.minor_) + " does not exist");
  if (m.major_ > kFormatMajor)
    throw VersionError(at + " has format version " + version_string(m.major_, m.minor_) +
                       ", newer than this library reads (format " + version_string(kFormatMajor, kFormatMinor) +
                       ", any " + std::to_string(kFormatMajor) + ".x): use a newer manikin or rebuild the model");

  // 2. Header: its own size, then its checksum, before trusting any other field.
  const std::uint32_t header_size = load<std::uint32_t>(d + header_at::kHeaderSize);
  if (header_size < kHeaderSize || header_size % 8 != 0 || header_size > size)
    throw corrupt("header size " + std::to_string(header_size) + " is invalid (at least " +
                  std::to_string(kHeaderSize) + ", a multiple of 8, within the file of " + std::to_string(size) +
                  " bytes)");
  const std::uint64_t stored_header_hash = load<std::uint64_t>(d + header_size - 8);
  const std::uint64_t header_hash = xxh64(d, header_size - 8);
  if (stored_header_hash != header_hash)
    throw corrupt("header checksum mismatch: stored " + hex64(stored_header_hash) + ", computed " + hex64(header_hash));

  m.flags_ = load<std::uint32_t>(d + header_at::kFlags);
  if (m.flags_ & kRequiredFlagMask)
    throw VersionError(at + " (format " + version_string(m.major_, m.minor_) + ") requires features this library (format " +
                       version_string(kFormatMajor, kFormatMinor) + ") does not know: header flags " +
                       hex64(m.flags_ & kRequiredFlagMask));
  const std::uint64_t recorded_size = load<std::uint64_t>(d + header_at::kFileSize);
  if (recorded_size != size)
    throw corrupt(recorded_size > size ? "truncated: the header records " + std::to_string(recorded_size) +
                                             " bytes, the file has " + std::to_string(size)
                                       : "the file has " + std::to_string(size) + " bytes, " +
                                             std::to_string(size - recorded_size) +
                                             " more than the header records (" + std::to_string(recorded_size) + ")");

  // 3. Section table.
  const std::uint32_t entry_size = load<std::uint32_t>(d + header_at::kEntrySize);
  const std::uint32_t count = load<std::uint32_t>(d + header_at::kSectionCount);
  const std::uint64_t table_offset = load<std::uint64_t>(d + header_at::kTableOffset);
  if (entry_size < kEntrySize || entry_size % 8 != 0)
    throw corrupt("section-table entry size " + std::to_string(entry_size) + " is invalid (at least " +
                  std::to_string(kEntrySize) + ", a multiple of 8)");
  const std::uint64_t table_bytes = static_cast<std::uint64_t>(count) * entry_size;
  if (table_offset < header_size || table_offset % 8 != 0 || table_offset > size || table_bytes > size - table_offset)
    throw corrupt("the section table (" + std::to_string(count) + " entries of " + std::to_string(entry_size) +
                  " bytes at offset " + std::to_string(table_offset) + ") does not lie within the file of " +
                  std::to_string(size) + " bytes after the header");
  const std::uint64_t stored_table_hash = load<std::uint64_t>(d + header_at::kTableHash);
  const std::uint64_t table_hash = xxh64(d + table_offset, static_cast<std::size_t>(table_bytes));
  if (stored_table_hash != table_hash)
    throw corrupt("section-table checksum mismatch: stored " + hex64(stored_table_hash) + ", computed " +
                  hex64(table_hash));

  std::vector<Extent> extents;
  extents.reserve(count + 2);
  extents.push_back({0, header_size, "the header"});
  extents.push_back({table_offset, table_offset + table_bytes, "the section table"});
  m.sections_.reserve(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    const unsigned char* e = d + table_offset + static_cast<std::uint64_t>(i) * entry_size;
    const std::string entry_at_text = "section-table entry " + std::to_string(i);
    const unsigned char* name_end =
        static_cast<const unsigned char*>(std::memchr(e + entry_at::kName, 0, kNameCapacity));
    if (!name_end) throw corrupt(entry_at_text + ": the name is not NUL-terminated within " + std::to_string(kNameCapacity) + " bytes");
    SectionInfo s;
    s.name.assign(reinterpret_cast<const char*>(e), static_cast<std::size_t>(name_end - e));
    if (s.name.empty()) throw corrupt(entry_at_text + ": the name is empty");
    for (char c : s.name)
      if (c < 0x21 || c > 0x7E) throw corrupt(entry_at_text + ": the name " + quoted_prefix(e, s.name.size()) + " has a byte that is not printable ASCII");
    for (const unsigned char* p = name_end; p < e + kNameCapacity; ++p)
      if (*p) throw corrupt(entry_at_text + " ('" + s.name + "'): the padding after the name is not zero");
    const std::string sec = "section '" + s.name + "'";
    s.offset = load<std::uint64_t>(e + entry_at::kOffset);
    s.size = load<std::uint64_t>(e + entry_at::kSize);
    s.hash = load<std::uint64_t>(e + entry_at::kHash);
    s.dtype = load<std::uint16_t>(e + entry_at::kDType);
    s.rank = load<std::uint16_t>(e + entry_at::kRank);
    s.flags = load<std::uint32_t>(e + entry_at::kFlags);
    for (std::size_t k = 0; k < kMaxRank; ++k) s.dims[k] = load<std::uint64_t>(e + entry_at::kDims + 8 * k);

    if (s.offset % kAlignment != 0)
      throw corrupt(sec + ": offset " + std::to_string(s.offset) + " is not a multiple of " + std::to_string(kAlignment));
    if (s.offset > size || s.size > size - s.offset)
      throw corrupt(sec + " (" + std::to_string(s.size) + " bytes at offset " + std::to_string(s.offset) +
                    ") extends past the end of the file (" + std::to_string(size) + " bytes)");
    if (s.flags & kRequiredFlagMask)
      throw VersionError(at + ": " + sec + " requires features this library (format " +
                         version_string(kFormatMajor, kFormatMinor) + ") does not know: flags " +
                         hex64(s.flags & kRequiredFlagMask));
    if (s.rank > kMaxRank) throw corrupt(sec + ": rank " + std::to_string(s.rank) + " exceeds " + std::to_string(kMaxRank));
    for (std::size_t k = s.rank; k < kMaxRank; ++k)
      if (s.dims[k] != 0) throw corrupt(sec + ": dimension " + std::to_string(k) + " is set beyond its rank " + std::to_string(s.rank));
    if (s.known_type()) {
      const DType t = s.type();
      std::uint64_t expected = 0;
      if (t == DType::Bytes || t == DType::Text || t == DType::KeyValue) {
        if (s.rank != 0) throw corrupt(sec + ": a " + dtype_name(s.dtype) + " section has rank 0, not " + std::to_string(s.rank));
      } else if (!dtype_payload_size(t, s.rank, s.dims.data(), &expected)) {
        throw corrupt(sec + ": the shape " + s.shape_string() + " of its " + dtype_name(s.dtype) + " data is invalid");
      } else if (expected != s.size) {
        throw corrupt(sec + ": " + dtype_name(s.dtype) + " " + s.shape_string() + " needs " + std::to_string(expected) +
                      " bytes, the table records " + std::to_string(s.size));
      }
    }
    extents.push_back({s.offset, s.offset + s.size, sec});
    m.sections_.push_back(std::move(s));
  }

  // 4. Names unique; extents disjoint; every byte outside them zero.
  m.by_name_.resize(count);
  for (std::uint32_t i = 0; i < count; ++i) m.by_name_[i] = i;
  std::sort(m.by_name_.begin(), m.by_name_.end(),
            [&](std::uint32_t a, std::uint32_t b) { return m.sections_[a].name < m.sections_[b].name; });
  for (std::size_t i = 1; i < m.by_name_.size(); ++i)
    if (m.sections_[m.by_name_[i]].name == m.sections_[m.by_name_[i - 1]].name)
      throw corrupt("two sections are named '" + m.sections_[m.by_name_[i]].name + "'");

  std::stable_sort(extents.begin(), extents.end(), [](const Extent& a, const Extent& b) { return a.begin < b.begin; });
  std::uint64_t covered = 0;
  const Extent* last = nullptr;
  for (const Extent& x : extents) {
    if (x.begin == x.end) continue;  // an empty section occupies no bytes
    if (last && x.begin < last->end)
      throw corrupt(x.what + " (" + range_string(x.begin, x.end) + ") overlaps " + last->what + " (" +
                    range_string(last->begin, last->end) + ")");
    for (std::uint64_t p = covered; p < x.begin; ++p)
      if (d[p]) throw corrupt("byte " + std::to_string(p) + ", in the padding before " + x.what + ", is not zero");
    covered = x.end;
    last = &x;
  }
  for (std::uint64_t p = covered; p < size; ++p)
    if (d[p]) throw corrupt("byte " + std::to_string(p) + ", in the padding at the end of the file, is not zero");

  m.state_ = std::make_unique<std::atomic<std::uint8_t>[]>(count);
  for (std::uint32_t i = 0; i < count; ++i) m.state_[i].store(0, std::memory_order_relaxed);
  if (verify == Verify::OnOpen) m.verify_all();
  return m;
}

void ModelFile::verify_section(std::size_t index) const {
  std::uint8_t st = state_[index].load(std::memory_order_acquire);
  if (st == 0) {
    const SectionInfo& s = sections_[index];
    const std::uint64_t h = xxh64(bytes_->data() + s.offset, static_cast<std::size_t>(s.size));
    st = h == s.hash ? 1 : 2;
    state_[index].store(st, std::memory_order_release);
  }
  if (st == 2) {
    const SectionInfo& s = sections_[index];
    throw CorruptError(where() + ": section '" + s.name + "' (" + range_string(s.offset, s.offset + s.size) +
                       ") checksum mismatch: stored " + hex64(s.hash) + ", computed " +
                       hex64(xxh64(bytes_->data() + s.offset, static_cast<std::size_t>(s.size))));
  }
}

void ModelFile::verify_all() const {
  for (std::size_t i = 0; i < sections_.size(); ++i) verify_section(i);
}

std::ptrdiff_t ModelFile::find(std::string_view name) const noexcept {
  const auto it = std::lower_bound(by_name_.begin(), by_name_.end(), name,
                                   [&](std::uint32_t i, std::string_view n) { return sections_[i].name < n; });
  if (it == by_name_.end() || sections_[*it].name != name) return -1;
  return static_cast<std::ptrdiff_t>(*it);
}

std::size_t ModelFile::index_of(std::string_view name) const {
  const std::ptrdiff_t i = find(name);
  if (i < 0) throw NotFoundError(where() + " has no section '" + std::string(name) + "'");
  return static_cast<std::size_t>(i);
}

const SectionInfo& ModelFile::section(std::string_view name) const { return sections_[index_of(name)]; }

std::string_view ModelFile::payload(std::size_t index) const {
  if (index >= sections_.size())
    throw InvalidInputError("section index " + std::to_string(index) + " is not below the section count " +
                            std::to_string(sections_.size()));
  verify_section(index);
  const SectionInfo& s = sections_[index];
  return {reinterpret_cast<const char*>(bytes_->data() + s.offset), static_cast<std::size_t>(s.size)};
}

}  // namespace mnk::model
