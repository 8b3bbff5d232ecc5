// manikin info FILE [--group NAME]: what a mesh file holds and what is wrong with it.
#include <cinttypes>
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

int info_command(const Args& args) {
  const std::string usage = "manikin info FILE [--group NAME]";
  std::string path, group;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--help") {
      std::printf("usage: %s\nPrints counts, bounding box, genus, watertightness and problems.\n", usage.c_str());
      return kOk;
    } else if (args[i] == "--group") {
      if (++i == args.size()) return usage_error("info", "--group needs a name", usage);
      group = args[i];
    } else if (path.empty() && args[i].rfind("--", 0) != 0) {
      path = args[i];
    } else {
      return usage_error("info", "unexpected argument '" + args[i] + "'", usage);
    }
  }
  if (path.empty()) return usage_error("info", "no mesh file given", usage);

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
