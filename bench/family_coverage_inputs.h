// What the two boundary-family coverage programs (family_coverage_eval, family_coverage_diagnosis)
// read: the model, the ANSUR II table and its split, and the key item sets they evaluate.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/ansur_table.h"
#include "measure/items.h"
#include "model/model_file.h"
#include "model/model_store.h"

namespace mnk::bench {

struct CoverageInputs {
  std::shared_ptr<const model::ShapeModel> shape;
  io::AnsurTable table;
  std::unordered_map<int64_t, io::Split> split;
};

inline CoverageInputs read_coverage_inputs(const std::string& model_path) {
  const std::string ansur = std::string(MANIKIN_DEFAULT_SHARED_DIR) + "/data/ansur2";
  return {model::load_shape_model(model::ModelFile::open(model_path)), io::read_ansur(ansur),
          io::read_split(ansur + "/split.csv")};
}

// The index of a thesis item id in measure::standard_items(), or -1.
inline int standard_index(const std::string& id) {
  const auto& items = measure::standard_items();
  for (std::size_t i = 0; i < items.size(); ++i)
    if (items[i].id == id) return static_cast<int>(i);
  return -1;
}

// The key item sets of the coverage tables (docs/families.md).
inline const std::vector<std::vector<std::string>>& coverage_key_sets() {
  static const std::vector<std::vector<std::string>> sets = {
      {"stature", "weight"}, {"stature", "knee_height", "hip_circumference"},
      {"stature", "weight", "chest_circumference", "waist_circumference"}};
  return sets;
}

}  // namespace mnk::bench
