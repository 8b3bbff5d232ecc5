#include "tetra/tet_mesh.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::tetra {

double tet_signed_volume6(const TetMesh& mesh, Eigen::Index t) {
  const Eigen::Vector3d a = mesh.V.row(mesh.T(t, 0)).transpose();
  const Eigen::Vector3d b = mesh.V.row(mesh.T(t, 1)).transpose() - a;
  const Eigen::Vector3d c = mesh.V.row(mesh.T(t, 2)).transpose() - a;
  const Eigen::Vector3d d = mesh.V.row(mesh.T(t, 3)).transpose() - a;
  return b.dot(c.cross(d));
}

double total_volume(const TetMesh& mesh) {
  double sum = 0;
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t) sum += tet_signed_volume6(mesh, t);
  return sum / 6.0;
}

void check_tet_mesh(const TetMesh& mesh) {
  if (!mesh.V.allFinite()) throw InvalidInputError("a node coordinate is not finite");
  const auto n = static_cast<int32_t>(mesh.V.rows());
  auto check = [n](const auto& M, const char* what) {
    for (Eigen::Index r = 0; r < M.rows(); ++r)
      for (Eigen::Index c = 0; c < M.cols(); ++c)
        if (M(r, c) < 0 || M(r, c) >= n)
          throw InvalidInputError(std::string(what) + " " + std::to_string(r) + " uses node " +
                                  std::to_string(M(r, c)) + " of " + std::to_string(n));
  };
  check(mesh.T, "tet");
  check(mesh.boundary, "boundary face");
}

}  // namespace mnk::tetra
