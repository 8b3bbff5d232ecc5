// The boundary families' coverage on the ANSUR II test people: for each gender, key item set
// and accommodation level, the share of the gender's test-split people inside the family's
// ellipsoid beside the level, for three ellipsoids:
// - "chi-square": the model's size Gaussian (fitted to its sample people), radius from the
//   chi-square law (the library before the calibrated radius);
// - "calibrated": what mnk_boundary_family gives: the same ellipsoid, radius calibrated on the
//   model's sample people (families::boundary_family_of_people);
// - "all train": the ellipsoid of every train-split person of the gender (the model holds
//   1500 of them per gender), radius calibrated on them: what a model holding the whole train
//   split's sizes would give.
// "SE" is the binomial standard error of a share at the level over the test people: the test
// split's own sampling noise. The test people are only measured, never fitted to.
// usage: build/bench/family_coverage_eval [MODEL.mnk]   (default models/default.mnk)
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "eval/subjects.h"
#include "families/boundary.h"
#include "family_coverage_inputs.h"
#include "io/ansur_table.h"
#include "measure/items.h"
#include "model/model_file.h"
#include "model/model_store.h"

using namespace mnk;

namespace {

// The people's values of some standard items (rows with a missing value left out).
Eigen::MatrixXd key_values(const std::vector<eval::Subject>& people, const std::vector<int>& items) {
  Eigen::MatrixXd X(static_cast<Eigen::Index>(people.size()), static_cast<Eigen::Index>(items.size()));
  Eigen::Index rows = 0;
  for (const auto& p : people) {
    bool finite = true;
    for (std::size_t k = 0; k < items.size(); ++k) {
      X(rows, static_cast<Eigen::Index>(k)) = p.truth[items[k]];
      finite = finite && std::isfinite(p.truth[items[k]]);
    }
    rows += finite;
  }
  X.conservativeResize(rows, X.cols());
  return X;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string model_path = argc > 1 ? argv[1] : MANIKIN_SOURCE_DIR "/models/default.mnk";
  const auto [shape, table, split] = bench::read_coverage_inputs(model_path);
  using bench::standard_index;
  const auto& key_sets = bench::coverage_key_sets();
  std::printf("| gender | key items | level | test people | chi-square: inside (points) | calibrated: inside (points) | "
              "all train: inside (points) | SE (points) |\n|---|---|---|---|---|---|---|---|\n");
  int within[3][2] = {};
  for (const model::Gender g : {model::Gender::Female, model::Gender::Male}) {
    const auto genders = g == model::Gender::Female ? eval::Genders::Female : eval::Genders::Male;
    const auto people = eval::split_subjects(table, split, io::Split::Test, 0, genders);
    const auto train = eval::split_subjects(table, split, io::Split::Train, 0, genders);
    const auto& gm = shape->gender(g);
    const families::Gaussian gauss{gm.completion->mean(), gm.completion->covariance()};
    const Eigen::MatrixXd model_people = gm.sizes;
    for (const auto& keys : key_sets) {
      std::vector<int> model_items, truth_items;
      std::string names;
      bool ok = true;
      for (const auto& id : keys) {
        const int m = shape->size_index(id), t = standard_index(id);
        if (m < 0 || t < 0) ok = false;
        model_items.push_back(m);
        truth_items.push_back(t);
        names += (names.empty() ? "" : ", ") + id;
      }
      if (!ok) {
        std::printf("| %s | %s | - | - | - | item missing |\n", model::gender_name(g), names.c_str());
        continue;
      }
      const Eigen::MatrixXd X = key_values(people, truth_items), T = key_values(train, truth_items);
      std::vector<int> all_columns(keys.size());
      for (std::size_t k = 0; k < keys.size(); ++k) all_columns[k] = static_cast<int>(k);
      for (double level : {0.90, 0.95, 0.99}) {
        const families::BoundaryFamily family[3] = {
            families::boundary_family(gauss, model_items, level, false),
            families::boundary_family_of_people(model_people, model_items, level, false),
            families::boundary_family_of_people(T, all_columns, level, false)};
        std::printf("| %s | %s | %.0f%% | %lld", model::gender_name(g), names.c_str(), 100 * level,
                    static_cast<long long>(X.rows()));
        for (int f = 0; f < 3; ++f) {
          const double inside = families::coverage(family[f], X);
          within[f][static_cast<int>(g)] += std::abs(inside - level) <= 0.02;
          std::printf(" | %.2f%% (%+.2f)", 100 * inside, 100 * (inside - level));
        }
        std::printf(" | %.2f |\n", 100 * std::sqrt(level * (1 - level) / static_cast<double>(X.rows())));
      }
    }
  }
  const char* kinds[3] = {"chi-square", "calibrated", "all train"};
  std::printf("\ncases within +-2 points (women, men):");
  for (int f = 0; f < 3; ++f) std::printf(" %s %d/9, %d/9;", kinds[f], within[f][0], within[f][1]);
  std::printf("\n");
  return 0;
}
