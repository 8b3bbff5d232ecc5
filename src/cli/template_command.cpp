// manikin template -o OUT [--up y|z] [--shared DIR]: writes the template body (mm, floor at 0).
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int template_command(const Args& args) {
  const std::string usage = "manikin template -o OUT [--up y|z] [--shared DIR]";
  std::string out, shared;
  int up = MNK_UP_Y;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf("usage: %s\nWrites the template body: MakeHuman hm08 base.obj group body, triangulated, in mm,\n"
                  "floor at 0, facing +Z (Y up) or -Y (--up z).\n", usage.c_str());
      return kOk;
    } else if ((a == "-o" || a == "--up" || a == "--shared") && i + 1 == args.size()) {
      return usage_error("template", a + " needs a value", usage);
    } else if (a == "-o") {
      out = args[++i];
    } else if (a == "--up") {
      const std::string v = args[++i];
      if (v != "y" && v != "z") return usage_error("template", "--up is y or z", usage);
      up = v == "z" ? MNK_UP_Z : MNK_UP_Y;
    } else if (a == "--shared") {
      shared = args[++i];
    } else {
      return usage_error("template", "unexpected argument '" + a + "'", usage);
    }
  }
  if (out.empty()) return usage_error("template", "no output file (-o)", usage);
  mnk_template* t = nullptr;
  if (mnk_template_load(&t, shared_dir(shared).c_str()) != MNK_OK) return report_failure("cannot load the template");
  mnk_mesh* m = nullptr;
  int rc = mnk_template_mesh(&m, t, up);
  if (rc == MNK_OK) rc = mnk_mesh_write(m, out.c_str(), nullptr);
  mnk_mesh_free(m);
  mnk_template_free(t);
  return rc == MNK_OK ? kOk : report_failure("cannot write " + out);
}

}  // namespace cli
