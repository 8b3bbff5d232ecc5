// The one-dimensional distribution functions the families need: the standard normal quantile
// (percentile manikins) and the chi-square quantile (the accommodation ellipsoid of boundary
// manikins). Inverted by bisection on std::erfc / the regularized incomplete gamma function,
// to about 1e-12.
#pragma once

namespace mnk::families {

// Phi^{-1}(p) for p in (0, 1); InvalidInputError otherwise.
double normal_quantile(double p);

// P(a, x): the regularized lower incomplete gamma function, a > 0, x >= 0.
double regularized_gamma_p(double a, double x);

// The chi-square CDF with k degrees of freedom at x, and its quantile for p in (0, 1).
double chi_square_cdf(int k, double x);
double chi_square_quantile(int k, double p);

}  // namespace mnk::families
