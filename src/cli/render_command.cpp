// manikin render BODY -o OUT.png [--landmarks] [--view front|side] [--height PX] [--shared DIR]
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int render_command(const Args& args) {
  const std::string usage =
      "manikin render BODY -o OUT.png [--landmarks] [--view front|side] [--height PX] [--shared DIR]";
  std::string in, out, shared;
  bool landmarks = false;
  mnk_render_options ro = MNK_RENDER_OPTIONS_INIT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help") {
      std::printf(
          "usage: %s\nRenders a Y-up mesh to PNG. --landmarks draws the template's landmarks (the body must\n"
          "have the template's topology); hidden ones are drawn smaller and darker.\n",
          usage.c_str());
      return kOk;
    } else if (a == "--landmarks") {
      landmarks = true;
    } else if ((a == "-o" || a == "--view" || a == "--height" || a == "--shared") && i + 1 == args.size()) {
      return usage_error("render", a + " needs a value", usage);
    } else if (a == "-o") {
      out = args[++i];
    } else if (a == "--view") {
      const std::string v = args[++i];
      if (v != "front" && v != "side") return usage_error("render", "--view is front or side", usage);
      ro.view = v == "side" ? MNK_VIEW_SIDE : MNK_VIEW_FRONT;
    } else if (a == "--height") {
      ro.height = std::atoi(args[++i].c_str());
    } else if (a == "--shared") {
      shared = args[++i];
    } else if (a.rfind("-", 0) != 0 && in.empty()) {
      in = a;
    } else {
      return usage_error("render", "unexpected argument '" + a + "'", usage);
    }
  }
  if (in.empty() || out.empty()) return usage_error("render", "needs a mesh file and -o OUT.png", usage);
  mnk_mesh* mesh = nullptr;
  if (mnk_mesh_read(&mesh, in.c_str(), nullptr) != MNK_OK) return report_failure("cannot read " + in);
  std::vector<double> points;
  int rc = MNK_OK;
  if (landmarks) {
    mnk_template* t = nullptr;
    mnk_tape* tape = nullptr;
    size_t needed = 0;
    rc = mnk_template_load(&t, shared_dir(shared).c_str());
    if (rc == MNK_OK) rc = mnk_tape_new(&tape, t, nullptr);
    if (rc == MNK_OK) {
      mnk_tape_landmark_positions(tape, mesh, nullptr, 0, &needed);
      points.resize(needed);
      rc = mnk_tape_landmark_positions(tape, mesh, points.data(), points.size(), &needed);
    }
    mnk_tape_free(tape);
    mnk_template_free(t);
    if (rc != MNK_OK) {
      mnk_mesh_free(mesh);
      return report_failure("cannot place the landmarks on " + in);
    }
    ro.points = points.data();
    ro.n_points = points.size() / 3;
  }
  rc = mnk_render_png(mesh, out.c_str(), &ro);
  mnk_mesh_free(mesh);
  return rc == MNK_OK ? kOk : report_failure("cannot render " + out);
}

}  // namespace cli
