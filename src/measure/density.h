// How a body's volume becomes a weight. A mesh has a volume, not a mass: weight = volume x
// density. The default is one whole-body density; the population calibration may replace it.
#pragma once

namespace mnk::measure {

struct DensityModel {
  // Whole-body density in kg per litre. 1.0 is a placeholder between lean tissue (~1.06-1.10)
  // and fat (~0.90), lowered by the air in the lungs; the population issue calibrates it against
  // ANSUR II weights and the volumes of the fitted bodies.
  double kg_per_litre = 1.0;
};

}  // namespace mnk::measure
