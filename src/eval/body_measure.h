// A produced body measured with the tape, as a Prediction's value vector.
#pragma once

#include <Eigen/Core>

#include "measure/tape.h"
#include "mesh/tri_mesh.h"

namespace mnk::eval {

// V: a body in the body frame (mm). One value per measure::standard_items() entry: the tape's
// value where it measured the item (Ok), NaN where it could not or the item is not measured
// (gender, age) or the tape lacks it.
Eigen::VectorXd measure_standard_items(const measure::Tape& tape, const MatrixX3d& V);

}  // namespace mnk::eval
