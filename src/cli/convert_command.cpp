// manikin convert IN OUT [--ascii|--binary|--big-endian] [--group NAME]
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

int convert_command(const Args& args) {
  std::string in, out, group;
  int encoding = MNK_ENCODING_DEFAULT;
  CLI::App app = command_app("convert", "Converts a mesh file; the formats follow the file extensions (.obj .ply .stl .off).");
  app.add_option("input", in, "the mesh file to read")->required();
  app.add_option("output", out, "the mesh file to write")->required();
  auto* ascii = app.add_flag_callback("--ascii", [&] { encoding = MNK_ENCODING_ASCII; }, "write ASCII (PLY, STL)");
  auto* binary = app.add_flag_callback("--binary", [&] { encoding = MNK_ENCODING_BINARY_LE; },
                                       "write binary, little-endian (PLY, STL)");
  auto* big = app.add_flag_callback("--big-endian", [&] { encoding = MNK_ENCODING_BINARY_BE; }, "write big-endian PLY");
  ascii->excludes(binary)->excludes(big);
  binary->excludes(big);
  app.add_option("--group", group, "read only this OBJ face group");
  if (const auto exit = parse_options(app, args)) return *exit;

  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  if (!group.empty()) ro.group = group.c_str();
  mnk_mesh* mesh = nullptr;
  if (mnk_mesh_read(&mesh, in.c_str(), &ro) != MNK_OK) return report_failure("cannot read " + in);
  mnk_write_options wo = MNK_WRITE_OPTIONS_INIT;
  wo.encoding = encoding;
  const int rc = mnk_mesh_write(mesh, out.c_str(), &wo);
  mnk_mesh_free(mesh);
  if (rc != MNK_OK) return report_failure("cannot write " + out);
  std::printf("wrote %s\n", out.c_str());
  return kOk;
}

}  // namespace cli
