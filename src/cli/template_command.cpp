// manikin template -o OUT [--up y|z] [--shared DIR]: writes the template body (mm, floor at 0).
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int template_command(const Args& args) {
  std::string out, shared;
  int up = MNK_UP_Y;
  CLI::App app = command_app("template",
                             "Writes the template body: MakeHuman hm08 base.obj group body, triangulated, in mm,\n"
                             "floor at 0, facing +Z (Y up) or -Y (--up z).");
  app.add_option("-o,--output", out, "the mesh file to write")->required();
  add_choice<int>(app, "--up", up, {{"y", MNK_UP_Y}, {"z", MNK_UP_Z}}, "the up axis (default y)");
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;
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
