// Calibrates the body density (weight = volume x density) on the ANSUR II train split and
// measures its error on the test split (issue 7). Bodies are fitted to every item EXCEPT
// weight, so each volume comes from the body's shape alone; then density = argmin
// sum (w - rho V)^2 over the train subjects, and the test error is |rho V - w|.
//
// usage: population_density_eval [TRAIN_N [TEST_N]]   (subjects taken evenly over each split)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "io/ansur_table.h"
#include "population/ansur_items.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

using namespace mnk;

int main(int argc, char** argv) {
  const std::size_t train_n = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 200;
  const std::size_t test_n = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 100;
  const std::string shared = test::shared_dir();
  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  const population::TapeMeasure tape(shared, 1.0);  // "weight" = volume in litres
  fit::FitItems items = population::ansur_fit_items();
  const auto wi = static_cast<Eigen::Index>(items.weight);
  items.scale[wi] = std::numeric_limits<double>::infinity();
  const fit::BodyFitter fitter(model, tape, items, population::default_fit_options());
  const auto table = io::read_ansur(shared + "/data/ansur2");
  const auto split = io::read_split(shared + "/data/ansur2/split.csv");

  // Even spread over each split (both genders: the table lists males first).
  std::vector<const io::AnsurSubject*> train, test;
  for (const auto& s : table.subjects) (split.at(s.id) == io::Split::Train ? train : test).push_back(&s);
  auto spread = [](const std::vector<const io::AnsurSubject*>& all, std::size_t n) {
    std::vector<const io::AnsurSubject*> out;
    for (std::size_t k = 0; k < n && k < all.size(); ++k) out.push_back(all[k * all.size() / std::min(n, all.size())]);
    return out;
  };
  struct Row { bool male; double volume, weight; };
  auto fit_all = [&](const std::vector<const io::AnsurSubject*>& subjects) {
    std::vector<Row> rows;
    for (const auto* s : subjects) {
      const auto v = population::ansur_item_values(table, *s);
      const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
      const auto r = fitter.fit({s->male, s->age_years, s->dod_race}, y);
      rows.push_back({s->male, r.measured[wi], y[wi]});
    }
    return rows;
  };
  const auto tr = fit_all(spread(train, train_n));
  const auto te = fit_all(spread(test, test_n));
  double wv[3] = {0, 0, 0}, vv[3] = {0, 0, 0};  // female, male, pooled
  for (const auto& r : tr) {
    wv[r.male] += r.weight * r.volume, vv[r.male] += r.volume * r.volume;
    wv[2] += r.weight * r.volume, vv[2] += r.volume * r.volume;
  }
  const double rho[3] = {wv[0] / vv[0], wv[1] / vv[1], wv[2] / vv[2]};
  std::printf("train: %zu subjects; density female %.4f, male %.4f, pooled %.4f kg/L\n", tr.size(), rho[0], rho[1], rho[2]);
  double pooled = 0, gendered = 0, bias = 0;
  for (const auto& r : te) {
    pooled += std::abs(rho[2] * r.volume - r.weight);
    gendered += std::abs(rho[r.male] * r.volume - r.weight);
    bias += rho[2] * r.volume - r.weight;
  }
  const auto n = static_cast<double>(te.size());
  std::printf("test: %zu subjects; weight from shape alone, mean |error|: pooled density %.2f kg (bias %+.2f), "
              "per-gender density %.2f kg\n", te.size(), pooled / n, bias / n, gendered / n);
  return 0;
}
