// manikin info FILE [--group NAME]: what a mesh file holds and what is wrong with it; for a model
// file (.mnk), what `manikin model-info` says of it.
#include <cctype>
#include <cinttypes>
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

namespace {

bool is_model_path(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == "mnk";
}

}  // namespace

int info_command(const Args& args) {
  std::string path, group;
  CLI::App app = command_app("info",
                             "Prints counts, bounding box, genus, watertightness and problems of a mesh file, or\n"
                             "verifies a model file (.mnk) and says what it holds, as 'manikin model-info' does.");
  app.add_option("file", path, "the mesh file (.obj .ply .stl .off) or model file (.mnk)")->required();
  auto* group_opt = app.add_option("--group", group, "only this OBJ face group");
  if (const auto exit = parse_options(app, args)) return *exit;
  if (is_model_path(path)) {
    if (group_opt->count()) return usage_error("info", "--group applies to OBJ meshes, not to the model file " + path);
    mnk_model_options o = MNK_MODEL_OPTIONS_INIT;
    return print_model_info(path, o);
  }

  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  if (!group.empty()) ro.group = group.c_str();
  mnk_mesh* mesh = nullptr;
  if (mnk_mesh_read(&mesh, path.c_str(), &ro) != MNK_OK) return report_failure("cannot read " + path);
  mnk_mesh_report r = MNK_MESH_REPORT_INIT;
  if (mnk_mesh_validate(mesh, &r) != MNK_OK) {
    mnk_mesh_free(mesh);
    return report_failure("cannot check " + path);
  }
  std::printf("file          %s%s%s\n", path.c_str(), group.empty() ? "" : "  group ", group.c_str());
  std::printf("vertices      %" PRIu64 "\nfaces         %" PRIu64 " triangles\nedges         %" PRIu64 "\n",
              r.vertex_count, r.face_count, r.edge_count);
  std::printf("bbox min      %.6g %.6g %.6g\nbbox max      %.6g %.6g %.6g\n", r.bbox_min[0], r.bbox_min[1],
              r.bbox_min[2], r.bbox_max[0], r.bbox_max[1], r.bbox_max[2]);
  std::printf("size          %.6g x %.6g x %.6g\n", r.bbox_max[0] - r.bbox_min[0], r.bbox_max[1] - r.bbox_min[1],
              r.bbox_max[2] - r.bbox_min[2]);
  std::printf("components    %" PRIu64 "\neuler         %" PRId64 "\n", r.component_count, r.euler_characteristic);
  if (r.genus >= 0)
    std::printf("genus         %" PRId64 "\n", r.genus);
  else
    std::printf("genus         undefined (not a closed oriented manifold)\n");
  std::printf("manifold      %s\noriented      %s\nwatertight    %s\n", r.is_manifold ? "yes" : "no",
              r.is_oriented ? "yes" : "no", r.is_watertight ? "yes" : "no");
  const struct {
    const char* what;
    uint64_t n;
  } problems[] = {{"boundary edges", r.boundary_edge_count},
                  {"boundary loops", r.boundary_loop_count},
                  {"non-manifold edges", r.nonmanifold_edge_count},
                  {"non-manifold vertices", r.nonmanifold_vertex_count},
                  {"inconsistently oriented edges", r.inconsistent_edge_count},
                  {"degenerate faces", r.degenerate_face_count},
                  {"non-finite vertices", r.nonfinite_vertex_count},
                  {"isolated vertices", r.isolated_vertex_count}};
  bool any = false;
  for (const auto& p : problems)
    if (p.n) {
      std::printf("%s%" PRIu64 " %s", any ? ", " : "problems      ", p.n, p.what);
      any = true;
    }
  std::printf(any ? "\n" : "problems      none\n");
  // What the reader accepted with a warning (e.g. an STL without 'endsolid'), one line each.
  for (std::size_t k = 0; k < mnk_mesh_warning_count(mesh); ++k) {
    std::size_t needed = 0;
    mnk_mesh_warning(mesh, k, nullptr, 0, &needed);
    std::string w(needed, '\0');
    if (mnk_mesh_warning(mesh, k, w.data(), w.size(), &needed) == MNK_OK)
      std::printf("warning       %s\n", w.c_str());
  }
  mnk_mesh_free(mesh);
  return kOk;
}

}  // namespace cli
