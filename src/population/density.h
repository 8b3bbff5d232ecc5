// The whole-body densities that turn a fitted body's volume into its weight, per gender.
#pragma once

namespace mnk::population {

// kg per litre. Calibrated on the ANSUR II train split by `bench/population_density_eval 150 80`
// with the population's fit settings: 150 train subjects fitted to every item but weight, least
// squares w = rho * V per gender: women 1.0824, men 1.1690 (pooled 1.1466). On 80 test subjects
// the weight so predicted from shape alone is off by 2.83 kg on average (3.72 kg with the pooled
// density). The values are above real body density (~1.0-1.06) because they also absorb how far
// the tape's volume of a fitted MakeHuman body falls short of the subject's (docs/population.md).
inline constexpr double kDefaultDensityFemale = 1.0824;
inline constexpr double kDefaultDensityMale = 1.1690;

}  // namespace mnk::population
