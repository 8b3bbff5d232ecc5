#include "population/population_file.h"

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "core/error.h"
#include "io/mesh_io.h"
#include "population/float_codec.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the population file codec assumes a little-endian host");

namespace mnk::population {
namespace {

constexpr char kMagic[4] = {'M', 'N', 'K', 'P'};
constexpr char kRecordTag[4] = {'R', 'C', 'D', '1'};
constexpr char kTrailerTag[4] = {'E', 'N', 'D', '1'};

uint32_t crc(std::string_view b) {
  return static_cast<uint32_t>(crc32(0L, reinterpret_cast<const Bytef*>(b.data()), static_cast<uInt>(b.size())));
}

class Out {
 public:
  template <class T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s.append(b, sizeof(T));
  }
  void bytes(std::string_view b) {
    put<uint64_t>(b.size());
    s.append(b);
  }
  template <class T>
  void array(const std::vector<T>& v) {
    put<uint64_t>(v.size());
    s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void strings(const std::vector<std::string>& v) {
    put<uint64_t>(v.size());
    for (const auto& x : v) bytes(x);
  }
  std::string s;
};

class In {
 public:
  In(std::string_view b, std::string what) : b_(b), what_(std::move(what)) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data(), sizeof(T));
    b_.remove_prefix(sizeof(T));
    return v;
  }
  std::string_view bytes() {
    const uint64_t n = get<uint64_t>();
    need(n);
    const std::string_view v = b_.substr(0, n);
    b_.remove_prefix(n);
    return v;
  }
  template <class T>
  std::vector<T> array() {
    const uint64_t n = get<uint64_t>();
    if (n > b_.size() / sizeof(T)) fail();
    std::vector<T> v(n);
    if (n != 0) std::memcpy(v.data(), b_.data(), n * sizeof(T));  // an empty vector's data() may be null
    b_.remove_prefix(n * sizeof(T));
    return v;
  }
  std::vector<std::string> strings() {
    const uint64_t n = get<uint64_t>();
    if (n > b_.size() / 8) fail();
    std::vector<std::string> v;
    for (uint64_t k = 0; k < n; ++k) v.emplace_back(bytes());
    return v;
  }
  bool done() const { return b_.empty(); }
  [[noreturn]] void fail() const { throw CorruptError(what_ + " is truncated or malformed"); }

 private:
  void need(uint64_t n) const {
    if (n > b_.size()) fail();
  }
  std::string_view b_;
  std::string what_;
};

std::string encode_header(const PopulationHeader& h) {
  Out o;
  o.put<uint32_t>(h.vertex_count);
  o.array(h.reference);
  o.array(h.faces);
  o.strings(h.ansur_columns);
  o.strings(h.items);
  o.strings(h.coefficients);
  o.bytes(h.description);
  return o.s;
}

PopulationHeader decode_header(std::string_view b, uint32_t version) {
  In in(b, "population file header");
  PopulationHeader h;
  h.version = version;
  h.vertex_count = in.get<uint32_t>();
  h.reference = in.array<float>();
  h.faces = in.array<int32_t>();
  h.ansur_columns = in.strings();
  h.items = in.strings();
  h.coefficients = in.strings();
  h.description = std::string(in.bytes());
  if (!in.done() || h.reference.size() != 3ull * h.vertex_count) in.fail();
  // A body with a NaN or infinite coordinate is damage, not data (and NaN != NaN would make
  // the file's own header incompatible with itself on resume).
  for (float v : h.reference)
    if (!std::isfinite(v)) throw CorruptError("population file header: the reference body has a non-finite coordinate");
  return h;
}

void check_record(const PopulationHeader& h, const PopulationRecord& r) {
  auto check = [&](std::size_t got, std::size_t want, const char* what) {
    if (got != want)
      throw InvalidInputError("population record of subject " + std::to_string(r.subject_id) + ": " + what + " has " +
                              std::to_string(got) + " values, the file's header says " + std::to_string(want));
  };
  check(r.ansur.size(), h.ansur_columns.size(), "ansur");
  check(r.targets.size(), h.items.size(), "targets");
  check(r.measured.size(), h.items.size(), "measured");
  check(r.coefficients.size(), h.coefficients.size(), "coefficients");
  check(r.vertices.size(), 3ull * h.vertex_count, "vertices");
}

std::string encode_record(const PopulationHeader& h, const PopulationRecord& r) {
  Out o;
  o.put<int64_t>(r.subject_id);
  o.put<uint8_t>(static_cast<uint8_t>(r.split));
  o.put<uint8_t>(r.male ? 1 : 0);
  o.put<double>(r.age_years);
  o.put<int32_t>(r.dod_race);
  o.array(r.ansur);
  o.array(r.targets);
  o.array(r.coefficients);
  o.array(r.measured);
  o.put<double>(r.fit_cost);
  o.put<int32_t>(r.evaluations);
  o.bytes(encode_floats(r.vertices.data(), r.vertices.size(), h.reference.data()));
  return o.s;
}

PopulationRecord decode_record(const PopulationHeader& h, std::string_view b, std::size_t index) {
  In in(b, "population record " + std::to_string(index));
  PopulationRecord r;
  r.subject_id = in.get<int64_t>();
  const uint8_t split = in.get<uint8_t>();
  if (split > 1) in.fail();
  r.split = static_cast<io::Split>(split);
  r.male = in.get<uint8_t>() != 0;
  r.age_years = in.get<double>();
  r.dod_race = in.get<int32_t>();
  r.ansur = in.array<double>();
  r.targets = in.array<double>();
  r.coefficients = in.array<double>();
  r.measured = in.array<double>();
  r.fit_cost = in.get<double>();
  r.evaluations = in.get<int32_t>();
  r.vertices = decode_floats(in.bytes(), 3ull * h.vertex_count, h.reference.data());
  if (!in.done()) in.fail();
  for (float v : r.vertices)
    if (!std::isfinite(v))
      throw CorruptError("population record " + std::to_string(index) + ": the body has a non-finite coordinate");
  check_record(h, r);
  return r;
}

// One pass over a file's bytes: the header, then each record's extent and checksum.
struct Scan {
  PopulationHeader header;
  struct Extent {
    std::size_t offset, size;  // payload
    uint32_t crc;
  };
  std::vector<Extent> records;
  std::size_t good_end = 0;       // just after the last good record
  bool torn_tail = false;         // bytes after good_end that are not a valid record/trailer
  bool trailer = false;
};

Scan scan(std::string_view bytes, const std::string& path) {
  Scan s;
  if (bytes.size() < 16 || std::memcmp(bytes.data(), kMagic, 4) != 0)
    throw FormatError(path + " is not a manikin population file (no MNKP signature)");
  In in(bytes, path);
  in.get<uint32_t>();
  const uint32_t version = in.get<uint32_t>();
  if (version != kPopulationVersion)
    throw VersionError(path + " is population file version " + std::to_string(version) + ", this library reads " +
                       std::to_string(kPopulationVersion));
  const std::string_view header = in.bytes();
  if (in.get<uint32_t>() != crc(header)) throw CorruptError(path + ": header checksum mismatch");
  s.header = decode_header(header, version);
  std::size_t pos = 4 + 4 + 8 + header.size() + 4;
  s.good_end = pos;
  while (pos < bytes.size()) {
    const std::size_t left = bytes.size() - pos;
    if (left >= 20 && std::memcmp(bytes.data() + pos, kTrailerTag, 4) == 0) {
      uint64_t count;
      uint32_t chain, self;
      std::memcpy(&count, bytes.data() + pos + 4, 8);
      std::memcpy(&chain, bytes.data() + pos + 12, 4);
      std::memcpy(&self, bytes.data() + pos + 16, 4);
      std::vector<uint32_t> crcs;
      for (const auto& e : s.records) crcs.push_back(e.crc);
      const std::string_view c(reinterpret_cast<const char*>(crcs.data()), crcs.size() * 4);
      if (self != crc(std::string_view(bytes.data() + pos, 16)) || count != s.records.size() || chain != crc(c))
        throw CorruptError(path + ": trailer does not match the records (file checksum mismatch)");
      if (left != 20) throw CorruptError(path + ": data after the trailer");
      s.trailer = true;
      return s;
    }
    uint64_t size = 0;
    if (left >= 12) std::memcpy(&size, bytes.data() + pos + 4, 8);
    const bool fits = left >= 12 && std::memcmp(bytes.data() + pos, kRecordTag, 4) == 0 && size <= left - 12 &&
                      left - 12 - size >= 4;
    uint32_t stored = 0;
    if (fits) std::memcpy(&stored, bytes.data() + pos + 12 + size, 4);
    if (!fits || stored != crc(std::string_view(bytes.data() + pos + 12, size))) {
      // Only a torn last write may be bad: anything after it would be lost data.
      if (fits && pos + 12 + size + 4 < bytes.size())
        throw CorruptError(path + ": record " + std::to_string(s.records.size()) + " fails its checksum");
      s.torn_tail = true;
      return s;
    }
    s.records.push_back({pos + 12, static_cast<std::size_t>(size), stored});
    pos += 12 + size + 4;
    s.good_end = pos;
  }
  return s;
}

}  // namespace

bool PopulationHeader::compatible_with(const PopulationHeader& o) const {
  return version == o.version && vertex_count == o.vertex_count && reference == o.reference && faces == o.faces &&
         ansur_columns == o.ansur_columns && items == o.items && coefficients == o.coefficients &&
         protocol_adjusted() == o.protocol_adjusted();
}

bool PopulationHeader::protocol_adjusted() const { return description.rfind(kProtocolAdjustedMark, 0) == 0; }

PopulationWriter::PopulationWriter(const std::string& path, const PopulationHeader& header, bool resume)
    : path_(path), header_(header) {
  if (header_.reference.size() != 3ull * header_.vertex_count)
    throw InvalidInputError("population header: reference has " + std::to_string(header_.reference.size()) +
                            " values for " + std::to_string(header_.vertex_count) + " vertices");
  if (resume && std::filesystem::exists(path)) {
    const std::string bytes = io::read_file_bytes(path);
    const Scan s = scan(bytes, path);
    if (!s.header.compatible_with(header_))
      throw InvalidInputError(path + " was made with other items, coefficients or reference body, or " +
                              (header_.protocol_adjusted() ? "without" : "with") +
                              " the protocol adjustment; start a new file instead of resuming");
    for (std::size_t k = 0; k < s.records.size(); ++k) {
      const auto& e = s.records[k];
      // Verify the last record fully (it is the one a crash could have damaged).
      if (k + 1 == s.records.size()) decode_record(s.header, std::string_view(bytes).substr(e.offset, e.size), k);
      int64_t id;
      std::memcpy(&id, bytes.data() + e.offset, 8);
      ids_.insert(id);
      crcs_.push_back(e.crc);
    }
    std::error_code cut_error;
    std::filesystem::resize_file(path, s.good_end, cut_error);  // cut a torn record or the trailer
    if (cut_error) throw IoError("cannot resume " + path + ": " + cut_error.message());
  } else {
    // The header goes in atomically, so a kill or a full disk leaves either no file or one
    // that resumes; a finished file being replaced stays whole until then.
    const std::string h = encode_header(header_);
    Out o;
    o.s.append(kMagic, 4);
    o.put<uint32_t>(header_.version);
    o.bytes(h);
    o.put<uint32_t>(crc(h));
    io::write_file_bytes(path, o.s);
  }
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw IoError("cannot append to " + path + ": " + std::strerror(errno));
}

void PopulationWriter::write_durably(std::string_view bytes, const char* what) {
  // fsync per record: a record costs a body fit (seconds), the sync milliseconds, and a power
  // loss then loses at most the record being written.
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size() || std::fflush(file_) != 0 ||
      ::fsync(::fileno(file_)) != 0) {
    const std::string why = std::strerror(errno);
    std::fclose(file_);  // nothing may follow a torn record: later appends throw
    file_ = nullptr;
    throw IoError(std::string("cannot ") + what + " " + path_ + ": " + why);
  }
}

PopulationWriter::~PopulationWriter() {
  if (file_) std::fclose(file_);
}

void PopulationWriter::append(const PopulationRecord& r) {
  if (!file_) throw InvalidInputError("population file " + path_ + " is already finished (or a write to it failed)");
  check_record(header_, r);
  if (contains(r.subject_id))
    throw InvalidInputError("subject " + std::to_string(r.subject_id) + " is already in " + path_);
  const std::string payload = encode_record(header_, r);
  Out o;
  o.s.append(kRecordTag, 4);
  o.bytes(payload);
  const uint32_t c = crc(payload);
  o.put<uint32_t>(c);
  write_durably(o.s, "write");
  ids_.insert(r.subject_id);
  crcs_.push_back(c);
}

void PopulationWriter::finish() {
  if (!file_) throw InvalidInputError("population file " + path_ + " is already finished (or a write to it failed)");
  Out o;
  o.s.append(kTrailerTag, 4);
  o.put<uint64_t>(crcs_.size());
  o.put<uint32_t>(crc(std::string_view(reinterpret_cast<const char*>(crcs_.data()), crcs_.size() * 4)));
  o.put<uint32_t>(crc(o.s));
  write_durably(o.s, "finish");
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed) throw IoError("cannot finish " + path_ + ": " + std::strerror(errno));
}

PopulationFile read_population(const std::string& path, bool allow_unfinished) {
  return parse_population(io::read_file_bytes(path), path, allow_unfinished);
}

PopulationFile parse_population(std::string_view bytes, const std::string& path, bool allow_unfinished) {
  const Scan s = scan(bytes, path);
  if (s.torn_tail) throw CorruptError(path + ": the last record is truncated (an interrupted build; resume it)");
  if (!s.trailer && !allow_unfinished)
    throw CorruptError(path + ": no trailer, the build did not finish (" + std::to_string(s.records.size()) + " records)");
  PopulationFile f;
  f.header = s.header;
  f.complete = s.trailer;
  for (std::size_t k = 0; k < s.records.size(); ++k)
    f.records.push_back(decode_record(f.header, bytes.substr(s.records[k].offset, s.records[k].size), k));
  return f;
}

}  // namespace mnk::population
