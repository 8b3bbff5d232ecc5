#include "families/distributions.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::families {

namespace {

void check_probability(double p) {
  if (!(p > 0 && p < 1)) throw InvalidInputError("probability " + std::to_string(p) + " is not in (0, 1)");
}

template <class F>
double bisect(F increasing, double target, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, std::abs(hi)); ++i) {
    const double mid = 0.5 * (lo + hi);
    (increasing(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double normal_quantile(double p) {
  check_probability(p);
  return bisect([](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }, p, -40, 40);
}

double regularized_gamma_p(double a, double x) {
  if (!(a > 0) || !(x >= 0)) throw InvalidInputError("regularized_gamma_p needs a > 0 and x >= 0");
  if (x == 0) return 0;
  const double log_prefactor = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1) {  // the series sum x^n / (a (a+1) ... (a+n))
    double term = 1 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > 1e-17 * std::abs(sum); ++n) {
      term *= x / (a + n);
      sum += term;
    }
    return sum * std::exp(log_prefactor);
  }
  // Q(a, x) by its continued fraction (modified Lentz), P = 1 - Q.
  const double tiny = 1e-300;
  double b = x + 1 - a, c = 1 / tiny, d = 1 / b, h = d;
  for (int i = 1; i < 1000; ++i) {
    const double an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1) < 1e-16) break;
  }
  return 1 - std::exp(log_prefactor) * h;
}

double chi_square_cdf(int k, double x) {
  if (k < 1) throw InvalidInputError("chi-square needs k >= 1 degrees of freedom");
  return x <= 0 ? 0 : regularized_gamma_p(0.5 * k, 0.5 * x);
}

double chi_square_quantile(int k, double p) {
  check_probability(p);
  if (k < 1) throw InvalidInputError("chi-square needs k >= 1 degrees of freedom");
  double hi = k + 10.0;
  while (chi_square_cdf(k, hi) < p) hi *= 2;
  return bisect([k](double x) { return chi_square_cdf(k, x); }, p, 0, hi);
}

}  // namespace mnk::families
