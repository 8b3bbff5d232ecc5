// Golden-section refinement of an optimum that a scan has bracketed, shared by the searched
// girths (a largest or smallest level) and the section paths (the shortest plane angle).
#pragma once

#include <cmath>

namespace mnk::measure {

// Refines the minimum of sign * eval(x, result) on [lo, hi] in `iterations` golden-section steps
// (sign +1 for a minimum, -1 for a maximum) and takes the better of the last two points into
// (best_x, best_f, best_result) when it beats best_f. eval(x, result) returns the value at x and
// fills its result. Returns the width of the last bracket (how near the optimum is known).
template <class Result, class Eval>
double refine_golden_section(Eval&& eval, double lo, double hi, int iterations, double sign, double& best_x,
                           double& best_f, Result& best_result) {
  const double g = (std::sqrt(5.0) - 1) / 2;
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  Result r1, r2;
  double f1 = sign * eval(x1, r1), f2 = sign * eval(x2, r2);
  for (int it = 0; it < iterations; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, r2 = r1;
      x1 = hi - g * (hi - lo);
      f1 = sign * eval(x1, r1);
    } else {
      lo = x1, x1 = x2, f1 = f2, r1 = r2;
      x2 = lo + g * (hi - lo);
      f2 = sign * eval(x2, r2);
    }
  }
  if (f1 < sign * best_f) best_f = sign * f1, best_result = r1, best_x = x1;
  if (f2 < sign * best_f) best_f = sign * f2, best_result = r2, best_x = x2;
  return hi - lo;
}

}  // namespace mnk::measure
