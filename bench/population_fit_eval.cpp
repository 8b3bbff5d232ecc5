// Tuning aid for the population fit: fits N subjects spread over the train split with the
// given prior weight and Huber threshold and prints, per item, the mean and 95th percentile
// of |body - ANSUR II| and the share within the ISO limit, plus how many sliders end on a
// bound.  usage: population_fit_eval [N [PRIOR_WEIGHT [HUBER [ITERATIONS]]]]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "io/ansur_table.h"
#include "population/ansur_items.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

using namespace mnk;

int main(int argc, char** argv) {
  const std::size_t n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 40;
  fit::FitOptions opt = population::default_fit_options();
  if (argc > 2) opt.prior_weight = std::atof(argv[2]);
  if (argc > 3) opt.robust_threshold = std::atof(argv[3]);
  if (argc > 4) opt.max_iterations = std::atoi(argv[4]);
  const std::string shared = test::shared_dir();
  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  const population::TapeMeasure tape_female(shared, population::kDefaultDensityFemale);
  const population::TapeMeasure tape_male(shared, population::kDefaultDensityMale);
  const fit::BodyFitter fitter_female(model, tape_female, population::ansur_fit_items(), opt);
  const fit::BodyFitter fitter_male(model, tape_male, population::ansur_fit_items(), opt);
  const auto table = io::read_ansur(shared + "/data/ansur2");
  const auto split = io::read_split(shared + "/data/ansur2/split.csv");
  std::vector<const io::AnsurSubject*> train;
  for (const auto& s : table.subjects)
    if (split.at(s.id) == io::Split::Train) train.push_back(&s);
  const auto& items = population::ansur_items();
  std::vector<std::vector<double>> err(items.size());
  std::size_t at_bound = 0, sliders = 0, evaluations = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto* s = train[k * train.size() / n];
    const auto v = population::ansur_item_values(table, *s);
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    const auto& fitter = s->male ? fitter_male : fitter_female;
    const auto r = fitter.fit({s->male, s->age_years, s->dod_race}, y);
    for (std::size_t i = 0; i < items.size(); ++i)
      err[i].push_back(std::abs(r.measured[static_cast<Eigen::Index>(i)] - y[static_cast<Eigen::Index>(i)]));
    for (Eigen::Index j = 0; j < r.x.size(); ++j, ++sliders)
      at_bound += r.x[j] <= fitter.space().lower()[j] + 1e-9 || r.x[j] >= fitter.space().upper()[j] - 1e-9;
    evaluations += static_cast<std::size_t>(r.evaluations);
  }
  std::printf("%zu train subjects, prior weight %g, Huber %g, %d iterations: %.1f evaluations per subject, "
              "%.1f%% of sliders on a bound\n", n, opt.prior_weight, opt.robust_threshold, opt.max_iterations,
              static_cast<double>(evaluations) / n, 100.0 * at_bound / sliders);
  double within_sum = 0;
  int with_limit = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto e = err[i];
    std::sort(e.begin(), e.end());
    double mean = 0;
    for (double x : e) mean += x / e.size();
    const double p95 = e[std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.95 * e.size()))) - 1];
    const double lim = items[i].iso_limit;
    const double within = lim > 0 ? std::count_if(e.begin(), e.end(), [&](double x) { return x <= lim; }) / double(e.size()) : NAN;
    if (lim > 0) within_sum += within, ++with_limit;
    std::printf("  %-30s mean %7.2f  p95 %7.2f  within %5.1f%%\n", items[i].id.c_str(), mean, p95, 100 * within);
  }
  std::printf("mean share within limit over items: %.1f%%\n", 100 * within_sum / with_limit);
  return 0;
}
