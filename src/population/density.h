// The whole-body density that turns a fitted body's volume into its weight.
#pragma once

namespace mnk::population {

// kg per litre; calibrated on the ANSUR II train split (docs/population.md says how).
inline constexpr double kDefaultBodyDensity = 1.0;

}  // namespace mnk::population
