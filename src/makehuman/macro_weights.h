// The macro variables of the MakeHuman target space (gender, age, muscle, weight, height,
// proportions, ethnic mix) and the weight each of them gives the full-body targets in
// targets/macrodetails. Scheme: ../shared/docs/makehuman-targets.md, checked against the data.
#pragma once

#include <string>
#include <vector>

namespace mnk::makehuman {

// Every slider is in [0, 1]; the three ethnic shares are >= 0 and sum to 1.
struct MacroParams {
  double gender = 0.5;       // 0 female ... 1 male
  double age = 0.5;          // 0 = 1 y, 0.1875 = 11 y, 0.5 = 25 y, 1 = 90 y (see age_slider_from_years)
  double muscle = 0.5;       // 0 min, 0.5 average, 1 max
  double weight = 0.5;       // 0 min, 0.5 average, 1 max
  double height = 0.5;       // 0.5 neutral; below blends the minheight targets, above the maxheight ones
  double proportions = 0.5;  // 0.5 neutral; below: uncommon, above: ideal proportions
  double african = 1.0 / 3.0;
  double asian = 1.0 / 3.0;
  double caucasian = 1.0 / 3.0;
};

// Throws RangeError naming the first slider outside [0, 1] (or NaN), or an ethnic mix that
// has a negative share or does not sum to 1 within 1e-6.
void check_macro(const MacroParams& m);

// Piecewise-linear map between years and the age slider (1 y -> 0, 11 y -> 0.1875,
// 25 y -> 0.5, 90 y -> 1). Years outside [1, 90] throw RangeError.
double age_slider_from_years(double years);
double age_years_from_slider(double slider);

// A target's name relative to targets/ without ".target", and its coefficient.
struct WeightedTarget {
  std::string name;
  double weight;
};

// The full-body targets with a non-zero coefficient for `m`: race x gender x age,
// universal gender x age x muscle x weight, and the height and proportions targets (the same
// product times the slider's distance from 0.5, scaled to 1 at the ends). Checks m first.
std::vector<WeightedTarget> macro_targets(const MacroParams& m);

// Every target name macro_targets() can return for ages >= min_age_years (babies are
// excluded unless min_age_years < 11): what a library must load.
std::vector<std::string> all_macro_target_names(double min_age_years);

}  // namespace mnk::makehuman
