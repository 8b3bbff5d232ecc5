// libFuzzer target of the model-file reader. Any input may only be refused with an mnk::Error.
// What opens must satisfy the format's invariants (sections inside the file, aligned, disjoint;
// typed reads that succeed stay in bounds), and re-saving a fully verified file must give a file
// that opens again with the same sections.
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "core/error.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/model_reseal.h"  // tests/model
#include "model/model_writer.h"

namespace {

using namespace mnk::model;

void check_layout(const ModelFile& f) {
  for (const SectionInfo& s : f.sections()) {
    if (s.offset % kAlignment != 0 || s.offset > f.file_size() || s.size > f.file_size() - s.offset) std::abort();
    if (s.rank > kMaxRank) std::abort();
  }
}

void read_all(const ModelFile& f) {
  for (std::size_t i = 0; i < f.sections().size(); ++i) {
    const SectionInfo& s = f.sections()[i];
    try {
      const std::string_view p = f.payload(i);
      if (p.size() != s.size) std::abort();
      if (!s.known_type()) continue;
      switch (s.type()) {
        case DType::F32:
        case DType::F16:
        case DType::Q16: (void)read_floats(f, s.name); break;
        case DType::Text: (void)read_text(f, s.name); break;
        case DType::KeyValue: (void)read_key_values(f, s.name); break;
        case DType::F64:
          if (s.rank == 2) (void)matrix_view<double>(f, s.name).sum();
          break;
        case DType::I32: {
          const ArrayView<std::int32_t> v = array_view<std::int32_t>(f, s.name);
          if (v.size() * sizeof(std::int32_t) != s.size) std::abort();
          break;
        }
        default: break;
      }
    } catch (const mnk::Error&) {
    }
  }
}

void open_and_check(std::string_view bytes, Verify v) {
  std::unique_ptr<ModelFile> f;
  try {
    f = std::make_unique<ModelFile>(ModelFile::parse(FileBytes::copy_of(bytes.data(), bytes.size()), "fuzz", v));
    check_layout(*f);
    read_all(*f);
    f->verify_all();
  } catch (const mnk::Error&) {
    return;
  }
  // Fully verified: re-saving must work and give a valid file with the same sections. No catch
  // here: an error in this part is a finding.
  const std::string again = ModelWriter::copy_of(*f).serialize();
  const ModelFile g = ModelFile::parse(FileBytes::copy_of(again.data(), again.size()), "resaved");
  if (g.sections().size() != f->sections().size()) std::abort();
  for (std::size_t i = 0; i < f->sections().size(); ++i)
    if (g.sections()[i].name != f->sections()[i].name || g.payload(i) != f->payload(i)) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The key-value parser on the raw bytes, too: it is reached only behind a valid checksum.
  try {
    (void)parse_key_values(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz");
  } catch (const mnk::Error&) {
  }
  // As given, and with every checksum recomputed so the mutations reach the structural rules
  // and the typed readers behind them.
  std::string resealed(reinterpret_cast<const char*>(data), size);
  mnk::test::reseal_all(resealed);
  for (const std::string_view bytes : {std::string_view(reinterpret_cast<const char*>(data), size), std::string_view(resealed)})
    for (Verify v : {Verify::OnOpen, Verify::OnAccess}) open_and_check(bytes, v);
  return 0;
}
