// libFuzzer target of one mesh reader, chosen by MANIKIN_FUZZ_FORMAT (Obj, Ply, Stl or Off).
// A reader may only refuse input with an mnk::Error. Whatever it accepts must be a valid mesh
// that the format's own writer reproduces exactly; anything else aborts, which is a finding.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/mesh_io.h"

namespace {

constexpr mnk::io::Format kFormat = mnk::io::Format::MANIKIN_FUZZ_FORMAT;

// STL's default binary form rounds to float32; ASCII is exact for every format that has it.
constexpr mnk::io::Encoding kEncoding = mnk::io::Encoding::Ascii;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  mnk::TriMesh mesh;
  try {
    mesh = mnk::io::parse_mesh(bytes, kFormat, "fuzz");
  } catch (const mnk::Error&) {
    return 0;
  }
  // No exception may escape from here on: an accepted mesh is valid and round-trips.
  mnk::check_indices_and_finite(mesh);
  const mnk::TriMesh again = mnk::io::parse_mesh(mnk::io::format_mesh(mesh, kFormat, kEncoding), kFormat, "again");
  if (again.V != mesh.V || again.F != mesh.F || again.face_labels != mesh.face_labels ||
      again.label_names != mesh.label_names)
    std::abort();
  return 0;
}
