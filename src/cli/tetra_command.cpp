// manikin tetra SURFACE -o OUT.vtk [--quality Q] [--max-volume V] [--keep-surface] [--tetgen PROG]
// A tetrahedral volume mesh of a closed surface by TetGen (run as a separate program): writes
// OUT.vtk and OUT.node/.ele/.face, and prints the counts and both volumes.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

namespace {

std::string without_extension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? path.substr(0, dot) : path;
}

// The volume a closed surface encloses (divergence theorem), from its vertex and face buffers.
double enclosed_volume(const mnk_mesh* mesh) {
  std::vector<double> V(3 * mnk_mesh_vertex_count(mesh));
  std::vector<int32_t> F(3 * mnk_mesh_face_count(mesh));
  mnk_mesh_vertices(mesh, V.data(), V.size(), nullptr);
  mnk_mesh_faces(mesh, F.data(), F.size(), nullptr);
  double sum = 0;
  for (std::size_t f = 0; f < F.size(); f += 3) {
    const double* a = &V[3 * F[f]];
    const double* b = &V[3 * F[f + 1]];
    const double* c = &V[3 * F[f + 2]];
    sum += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return sum / 6.0;
}

}  // namespace

int tetra_command(const Args& args) {
  std::string in, out, program;
  mnk_tetra_options o = MNK_TETRA_OPTIONS_INIT;
  bool keep_surface = false, json = false;
  CLI::App app{"A tetrahedral volume mesh of a closed surface (for FE work), made by running Debian's "
               "`tetgen` program (AGPL, never linked). Writes OUT (.vtk, legacy VTK) and OUT's stem "
               ".node/.ele/.face (TetGen, 0-based).",
               "manikin tetra"};
  app.add_option("surface", in, "the closed surface (OBJ, PLY, STL, OFF)")->required();
  app.add_option("-o,--output", out, "the VTK file to write (.vtk)")->required();
  app.add_option("--quality", o.quality, "max radius-edge ratio (0 = off, else >= 1; default 2)");
  app.add_option("--max-volume", o.max_volume, "max tet volume in surface units cubed (0 = unbounded)");
  app.add_flag("--keep-surface", keep_surface, "add no points on the surface: its triangles are the boundary");
  app.add_option("--timeout", o.timeout_seconds, "seconds before tetgen is stopped (default 600)");
  app.add_option("--tetgen", program, "the tetgen program (default: tetgen on PATH)");
  app.add_flag("--json", json, "print the result as JSON");
  try {
    std::vector<std::string> reversed(args.rbegin(), args.rend());
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }
  o.keep_surface = keep_surface ? 1 : 0;
  if (!program.empty()) o.program = program.c_str();

  mnk_mesh* surface = nullptr;
  if (mnk_mesh_read(&surface, in.c_str(), nullptr) != MNK_OK) return report_failure("cannot read " + in);
  mnk_tetmesh* tets = nullptr;
  const int rc = mnk_tetrahedralize(&tets, surface, &o);
  const double surface_volume = rc == MNK_OK ? enclosed_volume(surface) : 0;
  mnk_mesh_free(surface);
  if (rc != MNK_OK) return report_failure("cannot tetrahedralize " + in);
  const std::string node = without_extension(out) + ".node";
  if (mnk_tetmesh_write(tets, out.c_str()) != MNK_OK || mnk_tetmesh_write(tets, node.c_str()) != MNK_OK) {
    mnk_tetmesh_free(tets);
    return report_failure("cannot write " + out);
  }
  const double volume = mnk_tetmesh_volume(tets);
  const double relative = surface_volume != 0 ? (volume - surface_volume) / surface_volume : NAN;
  if (json) {
    nlohmann::json j = {{"nodes", mnk_tetmesh_vertex_count(tets)},
                        {"tets", mnk_tetmesh_tet_count(tets)},
                        {"boundary_faces", mnk_tetmesh_boundary_face_count(tets)},
                        {"tet_volume", volume},
                        {"surface_volume", surface_volume},
                        {"relative_difference", relative},
                        {"vtk", out},
                        {"tetgen_node", node}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%zu nodes, %zu tets, %zu boundary faces\n", mnk_tetmesh_vertex_count(tets),
                mnk_tetmesh_tet_count(tets), mnk_tetmesh_boundary_face_count(tets));
    std::printf("volume %.6g (surface %.6g, difference %.3g%%)\n", volume, surface_volume, 100 * relative);
    std::printf("wrote %s and %s/.ele/.face\n", out.c_str(), node.c_str());
  }
  mnk_tetmesh_free(tets);
  return kOk;
}

}  // namespace cli
