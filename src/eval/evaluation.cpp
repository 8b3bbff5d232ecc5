#include "eval/evaluation.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <set>

#include "core/error.h"
#include "measure/items.h"

namespace mnk::eval {

const char* error_kind_name(ErrorKind k) { return k == ErrorKind::Requested ? "requested" : "unrequested"; }

EvalReport run_evaluation(const EvalOptions& options, const std::vector<Method*>& methods,
                          const std::vector<Subject>& test, const EvalProgress& progress) {
  if (methods.empty()) throw InvalidInputError("the evaluation needs at least one method");
  if (options.scenarios.empty()) throw InvalidInputError("the evaluation needs at least one scenario");
  std::set<std::string> names;
  for (const Method* m : methods) {
    if (!m) throw InvalidInputError("a method is NULL");
    if (!names.insert(m->name()).second) throw InvalidInputError("two methods are named '" + m->name() + "'");
  }
  const auto t_start = std::chrono::steady_clock::now();
  EvalReport report;
  report.options = options;
  report.subjects = test.size();
  for (const Method* m : methods) report.methods.emplace_back(m->name(), m->description());

  const auto& items = body_items();
  const std::size_t n_items = measure::standard_items().size();
  const std::size_t total = options.scenarios.size() * test.size();
  std::size_t done = 0;
  for (const Scenario sc : options.scenarios) {
    // per method: errors[item][kind], latencies
    std::vector<std::vector<std::array<ErrorSample, 2>>> errors(methods.size(),
                                                                std::vector<std::array<ErrorSample, 2>>(n_items));
    std::vector<std::vector<double>> seconds(methods.size());
    for (const auto& person : test) {
      const auto given = given_items(sc, person.id, options.seed);
      Eigen::VectorXd values(static_cast<Eigen::Index>(given.size()));
      for (std::size_t k = 0; k < given.size(); ++k) values[static_cast<Eigen::Index>(k)] = person.truth[given[k]];
      for (std::size_t mi = 0; mi < methods.size(); ++mi) {
        Method& m = *methods[mi];
        Prediction p;
        try {
          p = m.predict(person.male, given, values);
        } catch (const Error& e) {
          throw Error(e.code(), m.name() + ", scenario " + std::string(1, scenario_key(sc)) + ", subject " +
                                    std::to_string(person.id) + ": " + e.what());
        }
        if (p.values.size() != static_cast<Eigen::Index>(n_items))
          throw InternalError(m.name() + " returned " + std::to_string(p.values.size()) + " values, not one per item");
        seconds[mi].push_back(p.seconds);
        for (int item : items) {
          const bool requested = std::binary_search(given.begin(), given.end(), item);
          errors[mi][static_cast<std::size_t>(item)][requested ? 0 : 1].add(p.values[item], person.truth[item]);
        }
      }
      ++done;
      if (progress && !progress(done, total)) throw CancelledError("the progress callback stopped the evaluation");
    }
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
      for (int item : items)
        for (int k = 0; k < 2; ++k) {
          auto& e = errors[mi][static_cast<std::size_t>(item)][static_cast<std::size_t>(k)];
          if (e.count() + e.failures() > 0)
            report.rows.push_back({sc, methods[mi]->name(), item, static_cast<ErrorKind>(k), std::move(e)});
        }
      report.latency.push_back({sc, methods[mi]->name(), latency_stats(seconds[mi])});
    }
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return report;
}

EvalReport run_evaluation(const EvalOptions& options, const std::vector<Method*>& methods, const EvalProgress& progress) {
  const auto table = io::read_ansur(options.ansur_dir);
  const auto split = io::read_split(options.ansur_dir + "/split.csv");
  return run_evaluation(options, methods, split_subjects(table, split, io::Split::Test, options.subjects, options.genders), progress);
}

}  // namespace mnk::eval
