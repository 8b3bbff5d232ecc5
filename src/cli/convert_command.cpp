// manikin convert IN OUT [--ascii|--binary|--big-endian] [--group NAME]
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

int convert_command(const Args& args) {
  const std::string usage = "manikin convert IN OUT [--ascii | --binary | --big-endian] [--group NAME]";
  std::string in, out, group;
  int encoding = MNK_ENCODING_DEFAULT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf("usage: %s\nFormats follow the file extensions (.obj .ply .stl .off).\n", usage.c_str());
      return kOk;
    } else if (a == "--ascii") {
      encoding = MNK_ENCODING_ASCII;
    } else if (a == "--binary") {
      encoding = MNK_ENCODING_BINARY_LE;
    } else if (a == "--big-endian") {
      encoding = MNK_ENCODING_BINARY_BE;
    } else if (a == "--group") {
      if (++i == args.size()) return usage_error("convert", "--group needs a name", usage);
      group = args[i];
    } else if (a.rfind("--", 0) == 0) {
      return usage_error("convert", "unknown option '" + a + "'", usage);
    } else if (in.empty()) {
      in = a;
    } else if (out.empty()) {
      out = a;
    } else {
      return usage_error("convert", "unexpected argument '" + a + "'", usage);
    }
  }
  if (out.empty()) return usage_error("convert", "needs an input and an output file", usage);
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
