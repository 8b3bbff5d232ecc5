// The rigid motion (rotation + translation, no scale, no reflection) that best maps one point
// set onto another in the least-squares sense: Eigen::umeyama without scaling.
#pragma once

#include "mesh/tri_mesh.h"

namespace mnk::synth {

// P moved by the rigid motion that minimizes sum |R p_i + t - q_i|^2 over corresponding rows.
// P and Q have the same number of rows (at least 3 points not on a line for a unique rotation).
MatrixX3d align_rigidly(const MatrixX3d& P, const MatrixX3d& Q);

}  // namespace mnk::synth
