// The boundary families' coverage on the ANSUR II test people: for each gender, key item set
// and accommodation level, the share of the gender's test-split people inside the family's
// ellipsoid (from the model's size Gaussian, fitted to its sample people) beside the level.
// usage: build/bench/family_coverage_eval [MODEL.mnk]   (default models/default.mnk)
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "eval/subjects.h"
#include "families/boundary.h"
#include "io/ansur_table.h"
#include "measure/items.h"
#include "model/model_file.h"
#include "model/model_store.h"

int main(int argc, char** argv) {
  using namespace mnk;
  const std::string model_path = argc > 1 ? argv[1] : MANIKIN_SOURCE_DIR "/models/default.mnk";
  const std::string ansur = std::string(MANIKIN_DEFAULT_SHARED_DIR) + "/data/ansur2";
  const auto shape = model::load_shape_model(model::ModelFile::open(model_path));
  const io::AnsurTable table = io::read_ansur(ansur);
  const auto split = io::read_split(ansur + "/split.csv");
  const auto& items = measure::standard_items();
  auto standard_index = [&](const std::string& id) {
    for (std::size_t i = 0; i < items.size(); ++i)
      if (items[i].id == id) return static_cast<int>(i);
    return -1;
  };
  const std::vector<std::vector<std::string>> key_sets = {
      {"stature", "weight"}, {"stature", "knee_height", "hip_circumference"},
      {"stature", "weight", "chest_circumference", "waist_circumference"}};
  std::printf("| gender | key items | level | test people | inside | difference (points) |\n|---|---|---|---|---|---|\n");
  for (const model::Gender g : {model::Gender::Female, model::Gender::Male}) {
    const auto people = eval::split_subjects(table, split, io::Split::Test, 0,
                                             g == model::Gender::Female ? eval::Genders::Female : eval::Genders::Male);
    const auto& gm = shape->gender(g);
    const families::Gaussian gauss{gm.completion->mean(), gm.completion->covariance()};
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
      Eigen::MatrixXd X(static_cast<Eigen::Index>(people.size()), static_cast<Eigen::Index>(keys.size()));
      Eigen::Index rows = 0;
      for (const auto& p : people) {
        bool finite = true;
        for (std::size_t k = 0; k < keys.size(); ++k) {
          X(rows, static_cast<Eigen::Index>(k)) = p.truth[truth_items[k]];
          finite = finite && std::isfinite(p.truth[truth_items[k]]);
        }
        rows += finite;
      }
      X.conservativeResize(rows, X.cols());
      for (double level : {0.90, 0.95, 0.99}) {
        const auto family = families::boundary_family(gauss, model_items, level, false);
        const double inside = families::coverage(family, X);
        std::printf("| %s | %s | %.0f%% | %lld | %.2f%% | %+.2f |\n", model::gender_name(g), names.c_str(), 100 * level,
                    static_cast<long long>(rows), 100 * inside, 100 * (inside - level));
      }
    }
  }
  return 0;
}
