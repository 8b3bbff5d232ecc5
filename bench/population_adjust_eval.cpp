// The faithful population's second stage measured (issue 15 item 2): for N train people of
// ANSUR II, the population's fit (the MakeHuman target space on the 25 population items, as
// `manikin population` fits) and then the protocol adjustment (population/protocol_adjustment.h)
// onto every ANSUR II value of the person that the protocol tape takes. Per item the share of
// people within the item's ISO 20685 limit (1 kg for weight) and the mean absolute error,
// before and after the adjustment; per person the adjustment's time, steps and outcome.
//
// usage: population_adjust_eval [N [THREADS [OUT.md [EIGENFUNCTIONS [STEPS [MAX_ENERGY [TOLERANCE [CONTACT_MM [WEIGHT]]]]]]]]]
// (default 20 people, 2 threads, ProtocolAdjustmentOptions' defaults for the rest)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/cpu_clock.h"
#include "core/error.h"
#include "fit/body_fitter.h"
#include "io/ansur_table.h"
#include "makehuman/body_model.h"
#include "population/ansur_items.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/protocol_adjustment.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

using namespace mnk;

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Person {
  bool done = false, reached = false;
  double seconds = 0;      // the adjustment's wall time
  double cpu_seconds = 0;  // its CPU time (the thread's): what the load on a shared machine leaves alone
  int iterations = 0, crossings = 0;
  int differenced = 0, refreshes = 0;  // items without an analytic gradient; Jacobian refreshes
  int trials = 0, refused_on_probe = 0;  // line-search trials; of them refused before every item was measured
  bool energy_bounded = false;         // the change hit the energy bound
  double repair_radius = 0;
  std::vector<double> target, before, after;
  std::string problem;
};

}  // namespace

int main(int argc, char** argv) {
  const std::size_t n_people = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 20;
  const int threads = argc > 2 ? std::max(1, std::atoi(argv[2])) : 2;
  const std::string out_path = argc > 3 ? argv[3] : "population-adjust.md";
  const std::string shared = test::shared_dir();
  const auto t0 = std::chrono::steady_clock::now();

  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  const population::TapeMeasure tape_female(shared, population::kDefaultDensityFemale);
  const population::TapeMeasure tape_male(shared, population::kDefaultDensityMale);
  const fit::FitOptions fit_options = population::default_fit_options();
  const fit::BodyFitter fitter_female(model, std::cref(tape_female), population::ansur_fit_items(), fit_options);
  const fit::BodyFitter fitter_male(model, std::cref(tape_male), population::ansur_fit_items(), fit_options);
  const auto setup_start = std::chrono::steady_clock::now();
  population::ProtocolAdjustmentOptions options;
  if (argc > 4) options.basis.eigenfunctions = std::atoi(argv[4]);
  if (argc > 5) options.max_iterations = std::atoi(argv[5]);
  if (argc > 6) options.adjuster.max_energy = std::atof(argv[6]);
  if (argc > 7) options.tolerance_fraction = std::atof(argv[7]);
  if (argc > 8) options.basis.contact_radius = std::atof(argv[8]);
  if (argc > 9) options.target_weight = std::atof(argv[9]);
  const population::ProtocolAdjustment adjustment(shared, options);
  const double setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - setup_start).count();

  const auto table = io::read_ansur(shared + "/data/ansur2");
  const auto split = io::read_split(shared + "/data/ansur2/split.csv");
  std::vector<const io::AnsurSubject*> train;
  for (const auto& s : table.subjects)
    if (split.at(s.id) == io::Split::Train) train.push_back(&s);
  // Spread over the file, women and men interleaved (the file lists the men first).
  std::vector<const io::AnsurSubject*> spread[2], people;
  const std::size_t n = std::min(n_people, train.size());
  for (std::size_t k = 0; k < n; ++k) spread[train[k * train.size() / n]->male].push_back(train[k * train.size() / n]);
  for (std::size_t f = 0, m = 0; f + m < n;) {
    if (m == spread[1].size() || (f < spread[0].size() && f * spread[1].size() <= m * spread[0].size()))
      people.push_back(spread[0][f++]);
    else
      people.push_back(spread[1][m++]);
  }

  const auto& ids = adjustment.item_ids();
  std::vector<double> limit(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int i = adjustment.female_adjuster().measurer().find(ids[k]);
    const double iso = adjustment.female_adjuster().measurer().items()[static_cast<std::size_t>(i)].iso_limit;
    limit[k] = iso > 0 ? iso : 1.0;  // weight: 1 kg
  }

  std::vector<Person> results(people.size());
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  auto work = [&] {
    for (std::size_t p = next++; p < people.size(); p = next++) {
      const io::AnsurSubject& s = *people[p];
      Person r;
      try {
        const std::vector<double> fit_targets = population::ansur_item_values(table, s);
        const fit::FitResult fitted = (s.male ? fitter_male : fitter_female)
                                          .fit({s.male, s.age_years, s.dod_race},
                                               Eigen::Map<const Eigen::VectorXd>(fit_targets.data(),
                                                                                 static_cast<Eigen::Index>(fit_targets.size())));
        r.target = adjustment.targets(table, s);
        const auto a0 = std::chrono::steady_clock::now();
        const double c0 = thread_cpu_seconds();
        const population::ProtocolAdjusted a = adjustment.adjust(fitted.V, s.male, r.target);
        r.cpu_seconds = thread_cpu_seconds() - c0;
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - a0).count();
        r.reached = a.result.reached;
        r.iterations = a.result.iterations;
        r.differenced = a.result.differenced_items;
        r.refreshes = a.result.jacobian_refreshes;
        r.trials = a.result.trials;
        r.refused_on_probe = a.result.trials_refused_early;
        r.energy_bounded = a.result.energy_bounded;
        r.crossings = a.result.intersections_introduced;
        r.repair_radius = a.result.repair_radius;
        const auto& measurer = adjustment.female_adjuster().measurer();
        for (const auto& id : ids) {
          const auto& rep = a.result.items[static_cast<std::size_t>(measurer.find(id))];
          r.before.push_back(rep.before);
          r.after.push_back(rep.after);
        }
        if (!a.result.problems.empty()) r.problem = a.result.problems.front();
        if (r.crossings) r.problem += " | " + a.result.problems.back();
        r.done = true;
      } catch (const Error& e) {
        r.problem = e.what();
      }
      std::lock_guard<std::mutex> lock(mutex);
      std::fprintf(stderr, "person %zu/%zu (%s): %s, %.2f s (%.2f s CPU), %d steps, %d trials (%d refused early), %d differenced, %d refreshes%s%s%s\n", p + 1,
                   people.size(), s.male ? "man" : "woman", r.done ? (r.reached ? "reached" : "not reached") : "failed",
                   r.seconds, r.cpu_seconds, r.iterations, r.trials, r.refused_on_probe, r.differenced, r.refreshes, r.energy_bounded ? ", energy bounded" : "", r.problem.empty() ? "" : ": ", r.problem.c_str());
      results[p] = std::move(r);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();

  std::size_t done = 0, reached = 0, crossed = 0, repaired = 0;
  std::vector<double> seconds, cpu;
  for (const auto& r : results)
    if (r.done)
      ++done, reached += r.reached, crossed += r.crossings > 0, repaired += r.repair_radius > 0,
          seconds.push_back(r.seconds), cpu.push_back(r.cpu_seconds);
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu.begin(), cpu.end());
  double cpu_sum = 0;
  for (double c : cpu) cpu_sum += c;
  std::FILE* out = std::fopen(out_path.c_str(), "w");
  if (!out) return std::perror(out_path.c_str()), 1;
  std::fprintf(out, "# Protocol adjustment of population bodies (%zu train people)\n\n", people.size());
  std::fprintf(out, "`build/bench/population_adjust_eval %zu %d %s %d %d %g %g %g %g`: adjusted %zu, reached (every item within 0.25 ISO, "
                    "no crossing) %zu, repaired a crossing %zu, crossed itself (the population keeps the fitted body) %zu; adjustment wall time per body median %.2f s, max %.2f s (%d threads); "
                    "CPU time per body median %.2f s, max %.2f s, mean %.2f s; setup %.1f s; total %.0f s.\n\n",
               n_people, threads, out_path.c_str(), options.basis.eigenfunctions, options.max_iterations,
               options.adjuster.max_energy, options.tolerance_fraction, options.basis.contact_radius, options.target_weight, done, reached, repaired, crossed, seconds.empty() ? NAN : seconds[seconds.size() / 2],
               seconds.empty() ? NAN : seconds.back(), threads, median(cpu), cpu.empty() ? NAN : cpu.back(),
               cpu.empty() ? NAN : cpu_sum / static_cast<double>(cpu.size()), setup_seconds,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  std::fprintf(out, "| item | ISO limit | within ISO before | after | MAE before | after | mean error after |\n|---|---:|---:|---:|---:|---:|---:|\n");
  std::size_t items_95_before = 0, items_95_after = 0;
  double share_sum_before = 0, share_sum_after = 0;
  std::size_t shares = 0;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    std::size_t nb = 0, na = 0, cnt = 0;
    double eb = 0, ea = 0, bias = 0;  // bias: the mean signed error after (a conflict between definitions shows as one)
    for (const auto& r : results) {
      if (!r.done) continue;
      ++cnt;
      const double db = std::abs(r.before[k] - r.target[k]), da = std::abs(r.after[k] - r.target[k]);
      nb += db <= limit[k], na += da <= limit[k];
      eb += std::isfinite(db) ? db : 0, ea += std::isfinite(da) ? da : 0;
      bias += std::isfinite(da) ? r.after[k] - r.target[k] : 0;
    }
    if (!cnt) continue;
    const double sb = 100.0 * nb / cnt, sa = 100.0 * na / cnt;
    items_95_before += sb >= 95, items_95_after += sa >= 95;
    share_sum_before += sb, share_sum_after += sa, ++shares;
    std::fprintf(out, "| %s | %g | %.0f%% | %.0f%% | %.2f | %.2f | %+.2f |\n", ids[k].c_str(), limit[k], sb, sa, eb / cnt,
                 ea / cnt, bias / cnt);
  }
  const double mean_before = shares ? share_sum_before / shares : NAN, mean_after = shares ? share_sum_after / shares : NAN;
  std::fprintf(out, "\nItems within ISO for >= 95%% of the people: %zu of %zu before, %zu after. Mean share within ISO over the items: %.1f%% before, %.1f%% after.\n",
               items_95_before, ids.size(), items_95_after, mean_before, mean_after);
  std::fclose(out);
  std::printf("adjusted %zu of %zu, reached %zu, crossed %zu; items >= 95%% within ISO: before %zu, after %zu of %zu; "
              "mean share within ISO %.1f%% -> %.1f%%; median %.2f s (CPU %.2f s, max %.2f s); table in %s\n",
              done, people.size(), reached, crossed, items_95_before, items_95_after, ids.size(), mean_before, mean_after,
              seconds.empty() ? NAN : seconds[seconds.size() / 2], median(cpu), cpu.empty() ? NAN : cpu.back(), out_path.c_str());
  return 0;
}
