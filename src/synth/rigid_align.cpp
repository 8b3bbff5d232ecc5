#include "synth/rigid_align.h"

#include <Eigen/Geometry>

namespace mnk::synth {

MatrixX3d align_rigidly(const MatrixX3d& P, const MatrixX3d& Q) {
  // umeyama takes points as columns; the result is the 4 x 4 homogeneous transform P -> Q.
  const Eigen::Matrix3Xd p = P.transpose(), q = Q.transpose();
  const Eigen::Matrix4d T = Eigen::umeyama(p, q, false);
  MatrixX3d out = (P * T.topLeftCorner<3, 3>().transpose()).rowwise() + T.topRightCorner<3, 1>().transpose();
  return out;
}

}  // namespace mnk::synth
