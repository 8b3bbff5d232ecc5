#include "measure/volume.h"

namespace mnk::measure {

double enclosed_volume(const MatrixX3d& V, const MatrixX3i& F) {
  // Relative to the centroid, so that far-from-origin bodies lose no precision.
  const Eigen::RowVector3d o = V.colwise().mean();
  double six_v = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = (V.row(F(f, 0)) - o).transpose(), b = (V.row(F(f, 1)) - o).transpose(),
                          c = (V.row(F(f, 2)) - o).transpose();
    six_v += a.dot(b.cross(c));
  }
  return six_v / 6.0;
}

}  // namespace mnk::measure
