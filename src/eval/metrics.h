// Error and latency statistics of the evaluation.
#pragma once

#include <string>
#include <vector>

namespace mnk::eval {

// The q-quantile (q in [0, 1]) of `values` by linear interpolation between order statistics
// (R's type 7: position q (n - 1) in the sorted sample). NaN for an empty sample.
double quantile(std::vector<double> values, double q);

// |produced - real| of one item over many people, plus the people the method gave no value.
class ErrorSample {
 public:
  void add(double produced, double real);  // a NaN `produced` counts as a failure
  std::size_t count() const { return abs_errors_.size(); }
  std::size_t failures() const { return failures_; }
  double mean_abs() const;                 // NaN when empty
  double p95_abs() const { return quantile(abs_errors_, 0.95); }
  // The share of people (failures included, as outside) with |error| <= limit; NaN when
  // limit <= 0 (no ISO limit) or nobody was evaluated.
  double share_within(double limit) const;

 private:
  std::vector<double> abs_errors_;
  std::size_t failures_ = 0;
};

struct LatencyStats {
  double median_ms = 0, p95_ms = 0;
  std::size_t count = 0;
};
LatencyStats latency_stats(const std::vector<double>& seconds);

}  // namespace mnk::eval
