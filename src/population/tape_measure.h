// The measurement module's tape (src/measure) as the fitter's measurement function: a
// MakeHuman body in decimetres goes into the body frame (mm, floor at the template's lowest
// vertex) and the tape takes the items of ansur_items(), in that order.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::body {
struct Template;
}
namespace mnk::measure {
class Tape;
}

namespace mnk::population {

class TapeMeasure {
 public:
  // Loads the template and its landmarks from `shared_dir`; weight = volume x density.
  // InvalidInputError when the density is not in (0.5, 1.5) kg/L; NotFoundError when the
  // tape lacks one of the items.
  TapeMeasure(const std::string& shared_dir, double density_kg_per_litre);

  // V_dm: #13380 by 3 in decimetres. SolverError naming the item when the tape cannot take
  // one. Thread-safe.
  Eigen::VectorXd operator()(const MatrixX3d& V_dm) const;

  double density() const { return density_; }

 private:
  std::shared_ptr<const body::Template> template_;
  std::shared_ptr<const measure::Tape> tape_;
  std::vector<int> items_;
  double density_;
};

}  // namespace mnk::population
