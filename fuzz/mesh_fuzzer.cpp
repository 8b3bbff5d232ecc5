// libFuzzer target of one mesh reader, chosen by MANIKIN_FUZZ_FORMAT (Obj, Ply, Stl or Off).
// A reader may only refuse input with an mnk::Error. Whatever it accepts must be a valid mesh
// that the format's own writer reproduces exactly; anything else aborts, which is a finding.
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"

namespace {

using mnk::io::Encoding;
using mnk::io::Format;

constexpr Format kFormat = Format::MANIKIN_FUZZ_FORMAT;

// The encodings whose round trip is exact for any mesh (binary STL rounds to float32).
std::vector<Encoding> exact_encodings() {
  if (kFormat == Format::Ply) return {Encoding::Ascii, Encoding::BinaryLE, Encoding::BinaryBE};
  return {Encoding::Ascii};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  mnk::TriMesh mesh;
  try {
    mesh = mnk::io::parse_mesh(bytes, kFormat, "fuzz");
  } catch (const mnk::Error&) {
    return 0;
  }
  // No exception may escape from here on: an accepted mesh is valid and round-trips exactly.
  mnk::check_indices_and_finite(mesh);
  for (Encoding e : exact_encodings()) {
    const mnk::TriMesh again = mnk::io::parse_mesh(mnk::io::format_mesh(mesh, kFormat, e), kFormat, "again");
    if (again.V != mesh.V || again.F != mesh.F || again.face_labels != mesh.face_labels ||
        again.label_names != mesh.label_names)
      std::abort();
  }
  return 0;
}
