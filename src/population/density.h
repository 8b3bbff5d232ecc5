// The whole-body density that turns a fitted body's volume into its weight.
#pragma once

namespace mnk::population {

// kg per litre. Calibrated on the ANSUR II train split by bench/population_density_eval
// (150 train subjects fitted to every item but weight, least squares w = rho * V): 1.1663
// pooled (women 1.1209, men 1.1814); on 80 test subjects the weight so predicted from shape
// alone is off by 4.32 kg on average. It is higher than real body density (~1.0-1.06)
// because it also absorbs how the tape's volume of a MakeHuman body falls short of the
// subject's (docs/population.md).
inline constexpr double kDefaultBodyDensity = 1.1663;

}  // namespace mnk::population
