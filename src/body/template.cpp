#include "body/template.h"

#include <algorithm>
#include <cmath>
#include <Eigen/Dense>

#include "body/joint_points.h"
#include "body/landmark_table.h"
#include "core/error.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"
#include "mesh/topology.h"
#include "mesh/validate.h"

namespace mnk::body {

std::vector<int32_t> read_mirror_map(const std::string& path, Eigen::Index n_vertices) {
  const std::string bytes = io::read_file_bytes(path);
  std::vector<int32_t> mirror(static_cast<std::size_t>(n_vertices), -1);
  io::LineReader lines(bytes);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = line;
    const auto a = io::next_token(rest), b = io::next_token(rest);
    if (a.empty()) continue;
    int64_t v = 0, m = 0;
    if (!io::parse_int64(a, v) || !io::parse_int64(b, m))
      throw ParseError(path + ":" + std::to_string(lines.line_number()) + ": expected 'vertex mirror side'");
    // The file covers the whole base.obj; the body is its first n_vertices vertices.
    if (v < 0 || v >= n_vertices) continue;
    if (m < 0 || m >= n_vertices)
      throw InvalidInputError(path + ": body vertex " + std::to_string(v) + " mirrors to " + std::to_string(m) +
                              ", outside the body");
    mirror[static_cast<std::size_t>(v)] = static_cast<int32_t>(m);
  }
  for (Eigen::Index v = 0; v < n_vertices; ++v) {
    const int32_t m = mirror[v];
    if (m < 0) throw InvalidInputError(path + ": no mirror for body vertex " + std::to_string(v));
    if (mirror[m] != v) throw InvalidInputError(path + ": the map is not an involution at vertex " + std::to_string(v));
  }
  return mirror;
}

Template load_template(const std::string& shared_dir) {
  Template t = load_template_geometry(shared_dir);
  measure::LandmarkSet all = measure::parse_landmarks_csv(landmark_table_csv(), t.mesh.F, "src/body/landmarks.csv");
  for (const auto& p : t.landmarks.all()) all.add(p);
  t.landmarks = std::move(all);
  return t;
}

Template load_template_geometry(const std::string& shared_dir) {
  const std::string dir = shared_dir + "/data/makehuman-hm08";
  const TriMesh all = io::read_mesh(dir + "/base.obj");
  Template t;
  t.mesh = extract_label(all, "body");
  // extract_label renumbers in increasing old index; the body must be base.obj's first
  // vertices so that hm08.mirror and the targets (indexed on base.obj) apply unchanged.
  for (Eigen::Index v = 0; v < t.mesh.V.rows(); ++v)
    if (t.mesh.V.row(v) != all.V.row(v))
      throw CorruptError(dir + "/base.obj: the body group is not the file's first vertices");

  const double y_min = t.mesh.V.col(1).minCoeff();
  t.scale = 100.0;
  t.y_shift = -t.scale * y_min;
  t.mesh.V = to_body_frame(t.mesh.V, t);
  t.mesh.face_labels.clear();
  t.mesh.label_names.clear();

  const MeshReport r = validate_mesh(t.mesh);
  if (!r.is_watertight || r.component_count != 1)
    throw MeshError(dir + "/base.obj: the body group is not one closed, oriented, non-degenerate manifold");

  t.mirror = read_mirror_map(dir + "/mesh_metadata_mpfb2/hm08.mirror", t.mesh.V.rows());

  for (std::size_t li = 0; li < all.label_names.size(); ++li) {
    const std::string& name = all.label_names[li];
    if (name.rfind("joint-", 0) != 0) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    std::vector<char> used(all.vertex_count(), 0);
    int n = 0;
    for (std::size_t f = 0; f < all.face_count(); ++f)
      if (all.face_labels[f] == static_cast<int32_t>(li))
        for (int k = 0; k < 3; ++k)
          if (!used[all.F(f, k)]) {
            used[all.F(f, k)] = 1;
            sum += all.V.row(all.F(f, k)).transpose();
            ++n;
          }
    if (n == 0) continue;
    Eigen::Vector3d c = sum / n;
    c = t.scale * c + Eigen::Vector3d(0, t.y_shift, 0);
    t.joints.push_back({name.substr(6), c});
  }

  for (auto& p : joint_points(t)) t.landmarks.add(std::move(p));
  return t;
}

MatrixX3d to_body_frame(const MatrixX3d& V_dm, const Template& t) {
  MatrixX3d out = t.scale * V_dm;
  out.col(1).array() += t.y_shift;
  return out;
}

MatrixX3d to_up_axis(const MatrixX3d& V, UpAxis up) {
  if (up == UpAxis::Y) return V;
  MatrixX3d out(V.rows(), 3);
  out.col(0) = V.col(0);
  out.col(1) = -V.col(2);
  out.col(2) = V.col(1);
  return out;
}

}  // namespace mnk::body
