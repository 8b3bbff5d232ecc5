// How a body's volume becomes a weight. A mesh has a volume, not a mass: weight = volume x
// density. The default is one whole-body density; the population calibration may replace it.
#pragma once

namespace mnk::measure {

struct DensityModel {
  // Whole-body density in kg per litre. 1.0 is the value the thesis-era literature uses for a
  // body with lungs at normal volume (soft tissue ~1.06, fat ~0.90, lung air lowers the mean);
  // the population issue calibrates it against ANSUR II weights.
  double kg_per_litre = 1.0;
};

}  // namespace mnk::measure
