// manikin render BODY [BODY ...] -o OUT.png [--landmarks] [--view front|side] [--height PX] [--gap MM]
//   [--shared DIR]: several bodies are drawn side by side (a family).
#include <cstdio>
#include <string>
#include <vector>

#include "body_batch.h"
#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int render_command(const Args& args) {
  std::string out, shared;
  std::vector<std::string> bodies;
  double gap = 150;
  bool landmarks = false;
  mnk_render_options ro = MNK_RENDER_OPTIONS_INIT;
  uint32_t height = static_cast<uint32_t>(ro.height);
  CLI::App app = command_app("render",
                             "Renders a Y-up mesh to PNG. --landmarks draws the template's landmarks (the body must\n"
                             "have the template's topology); hidden ones are drawn smaller and darker. Several\n"
                             "bodies are drawn side by side, --gap mm apart across the view.");
  app.add_option("body", bodies, "the body's mesh file(s)")->required();
  add_number(app, "--gap", gap, "several bodies: the space between them, mm (default 150)");
  app.add_option("-o,--output", out, "the PNG file to write")->required();
  app.add_flag("--landmarks", landmarks, "draw the template's landmarks");
  add_choice<int>(app, "--view", ro.view, {{"front", MNK_VIEW_FRONT}, {"side", MNK_VIEW_SIDE}}, "the view (default front)");
  add_count(app, "--height", height, "image height in pixels (default " + std::to_string(ro.height) + ")", 1, 1u << 15);
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;
  ro.height = static_cast<int>(height);
  if (bodies.size() > 1) {
    if (landmarks) return usage_error("render", "--landmarks draws one body");
    std::vector<mnk_mesh*> meshes;
    bool ok = true;
    for (const auto& b : bodies) {
      mnk_mesh* m = nullptr;
      if (mnk_mesh_read(&m, b.c_str(), nullptr) != MNK_OK) {
        ok = report_failure("cannot read " + b) == kOk;
        break;
      }
      meshes.push_back(m);
    }
    ok = ok && write_contact_sheet(meshes, out, gap, ro.view, ro.height);
    for (mnk_mesh* m : meshes) mnk_mesh_free(m);
    return ok ? kOk : kFailure;
  }
  const std::string& in = bodies.front();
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
