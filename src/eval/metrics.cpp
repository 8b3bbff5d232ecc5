#include "eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mnk::eval {

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double pos = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

void ErrorSample::add(double produced, double real) {
  if (std::isfinite(produced)) abs_errors_.push_back(std::abs(produced - real));
  else ++failures_;
}

double ErrorSample::mean_abs() const {
  if (abs_errors_.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (double e : abs_errors_) sum += e;
  return sum / static_cast<double>(abs_errors_.size());
}

double ErrorSample::share_within(double limit) const {
  const std::size_t n = abs_errors_.size() + failures_;
  if (!(limit > 0) || n == 0) return std::numeric_limits<double>::quiet_NaN();
  const auto within = std::count_if(abs_errors_.begin(), abs_errors_.end(), [&](double e) { return e <= limit; });
  return static_cast<double>(within) / static_cast<double>(n);
}

LatencyStats latency_stats(const std::vector<double>& seconds) {
  LatencyStats s;
  s.count = seconds.size();
  s.median_ms = quantile(seconds, 0.5) * 1e3;
  s.p95_ms = quantile(seconds, 0.95) * 1e3;
  return s;
}

}  // namespace mnk::eval
