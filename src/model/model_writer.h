// Writing a model file. Sections are laid out in the order they were added, each at the next
// multiple of kAlignment; every byte that is not header, table or payload is zero, and nothing
// depends on time or memory addresses, so the same sections always give the same bytes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/model_format.h"

namespace mnk::model {

class ModelFile;
struct SectionInfo;

struct SectionData {
  std::string name;
  std::uint16_t dtype = 0;
  std::uint32_t flags = 0;
  std::vector<std::uint64_t> dims;  // rank = dims.size()
  std::string payload;
};

class ModelWriter {
 public:
  // Adds a section. Throws InvalidInputError for a name that is empty, longer than 63 bytes,
  // not printable ASCII or already used, for a rank above 4, or for a payload whose size does
  // not match the type and shape.
  void add(std::string name, DType type, std::vector<std::uint64_t> dims, std::string payload);

  // Adds a section exactly as a file holds it, also one of a type this library does not know
  // (so a file can be re-saved without losing what a newer writer put in it).
  void add_copy(const ModelFile& file, std::size_t index);

  const std::vector<SectionData>& sections() const noexcept { return sections_; }
  bool contains(std::string_view name) const noexcept;

  // The whole file.
  std::string serialize() const;
  // Writes serialize() to a temporary file beside `path`, flushes it to the disk and renames it
  // over `path` (io/atomic_file.h), so readers never see a half-written file. Throws IoError.
  void write(const std::string& path) const;

  // A writer holding every section of `file`, in its order: re-saving an unchanged file gives
  // the same bytes.
  static ModelWriter copy_of(const ModelFile& file);

 private:
  void add_checked(SectionData s);
  std::vector<SectionData> sections_;
};

}  // namespace mnk::model
