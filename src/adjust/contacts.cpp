#include "adjust/contacts.h"

#include <Eigen/Dense>
#include <algorithm>

#include "manifold/dense_types.h"
#include "manifold/point_index.h"

namespace mnk::adjust {

std::vector<std::pair<int32_t, int32_t>> contact_pairs(const TriMesh& mesh, double radius, double max_normal_dot) {
  const Eigen::Index nv = mesh.V.rows();
  // Area-weighted vertex normals.
  MatrixX3d N = MatrixX3d::Zero(nv, 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
    for (int k = 0; k < 3; ++k) N.row(mesh.F(f, k)) += n;
  }
  N.rowwise().normalize();
  const mnk::RowMatrix P = mesh.V;
  const manifold::PointIndex index(P);
  constexpr int kNeighbours = 24;  // enough to see past a vertex's own ring on the finest parts
  std::vector<std::pair<int32_t, int32_t>> out;
  for (Eigen::Index u = 0; u < nv; ++u) {
    for (int v : index.nearest(P.row(u).data(), kNeighbours)) {
      if (v <= u) continue;
      if ((P.row(u) - P.row(v)).norm() > radius) continue;
      if (N.row(u).dot(N.row(v)) > max_normal_dot) continue;
      out.emplace_back(static_cast<int32_t>(u), v);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace mnk::adjust
