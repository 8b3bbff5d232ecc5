// Reading a model file: a validated, immutable view of its header and section table, with each
// section's payload available in place (memory-mapped or read into an aligned buffer).
//
// Every structural rule of docs/model-format.md is checked when the file is opened; section
// checksums are verified either all at open (the default) or each at the first access to that
// section. A ModelFile is immutable once opened and may be used by any number of threads at once
// (lazy verification is synchronized).
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "model/mapped_file.h"
#include "model/model_format.h"

namespace mnk::model {

enum class Verify {
  OnOpen = 0,    // hash every section before open returns
  OnAccess = 1,  // hash a section the first time its payload is requested
};

struct OpenOptions {
  Verify verify = Verify::OnOpen;
  Backing backing = Backing::Auto;
};

struct SectionInfo {
  std::string name;
  std::uint64_t offset = 0;  // from the start of the file; a multiple of kAlignment
  std::uint64_t size = 0;    // payload bytes
  std::uint64_t hash = 0;    // XXH64 of the payload, as stored
  std::uint16_t dtype = 0;   // a DType when dtype_known(dtype)
  std::uint16_t rank = 0;
  std::uint32_t flags = 0;
  std::array<std::uint64_t, kMaxRank> dims{};

  bool known_type() const { return dtype_known(dtype); }
  DType type() const { return static_cast<DType>(dtype); }
  std::string shape_string() const;  // "[13380, 3]"
};

class ModelFile {
 public:
  // Throws IoError (cannot read), FormatError (not a model file), VersionError (newer major
  // version or unknown required feature) or CorruptError (truncated, inconsistent, checksum).
  static ModelFile open(const std::string& path, const OpenOptions& options = {});
  // The same checks over bytes already in memory; `name` appears in error messages.
  static ModelFile parse(FileBytes bytes, std::string name, Verify verify = Verify::OnOpen);

  ModelFile(ModelFile&&) noexcept = default;
  ModelFile& operator=(ModelFile&&) noexcept = default;

  std::uint16_t major_version() const noexcept { return major_; }
  std::uint16_t minor_version() const noexcept { return minor_; }
  std::uint32_t flags() const noexcept { return flags_; }
  const std::string& name() const noexcept { return name_; }
  std::size_t file_size() const noexcept { return bytes_ ? bytes_->size() : 0; }
  bool mapped() const noexcept { return bytes_ && bytes_->mapped(); }
  // Keeps the file's bytes (the map or the buffer), and so every payload, valid for as long as
  // the returned pointer or a copy lives, even after this ModelFile is gone: for data used in
  // place later (a shape model's float16 sample basis, decoded on first use).
  std::shared_ptr<const void> retain_bytes() const noexcept { return bytes_; }

  // Sections in table order.
  const std::vector<SectionInfo>& sections() const noexcept { return sections_; }
  // The index of the named section, or -1.
  std::ptrdiff_t find(std::string_view name) const noexcept;
  // The named section; NotFoundError when absent.
  const SectionInfo& section(std::string_view name) const;

  // The payload of section `index`, its checksum verified first (CorruptError on mismatch).
  std::string_view payload(std::size_t index) const;
  std::string_view payload(std::string_view name) const { return payload(index_of(name)); }

  // Verifies every section not verified yet; throws CorruptError for the first bad one.
  void verify_all() const;

 private:
  ModelFile() = default;
  std::size_t index_of(std::string_view name) const;
  void verify_section(std::size_t index) const;
  std::string where() const;  // "model file 'x.mnk'"

  std::shared_ptr<const FileBytes> bytes_;
  std::string name_;
  std::uint16_t major_ = 0;
  std::uint16_t minor_ = 0;
  std::uint32_t flags_ = 0;
  std::vector<SectionInfo> sections_;
  std::vector<std::uint32_t> by_name_;  // section indices sorted by name
  // Per section: 0 not verified yet, 1 verified good, 2 verified bad. Racing first accesses may
  // both hash a section; they reach the same verdict.
  std::unique_ptr<std::atomic<std::uint8_t>[]> state_;
};

// "0x0123456789abcdef"
std::string hex64(std::uint64_t v);

}  // namespace mnk::model
