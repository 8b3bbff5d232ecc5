#include "makehuman/body_model.h"

#include <cmath>

#include "core/error.h"

namespace mnk::makehuman {
namespace {

std::vector<std::string> names_to_load(const std::vector<LocalModifier>& modifiers, double min_age) {
  std::vector<std::string> names = all_macro_target_names(min_age);
  for (auto& n : modifier_target_names(modifiers)) names.push_back(std::move(n));
  return names;
}

}  // namespace

BodyModel::BodyModel(const std::string& makehuman_dir, std::vector<LocalModifier> modifiers,
                     const BodyModelOptions& options)
    : library_(makehuman_dir, names_to_load(modifiers, options.min_age_years), options.threads, options.vertex_count),
      modifiers_(std::move(modifiers)) {
  for (const auto& m : modifiers_) {
    Resolved r;
    for (const auto& t : m.lower) r.lower.push_back(library_.id(t));
    for (const auto& t : m.upper) r.upper.push_back(library_.id(t));
    resolved_.push_back(std::move(r));
  }
}

std::size_t BodyModel::modifier_index(const std::string& name) const {
  for (std::size_t j = 0; j < modifiers_.size(); ++j)
    if (modifiers_[j].name == name) return j;
  throw NotFoundError("the body model has no local modifier '" + name + "'");
}

void BodyModel::compose(const BodyParams& p, MatrixX3d& V) const {
  if (p.local.size() != modifiers_.size())
    throw RangeError("BodyParams.local has " + std::to_string(p.local.size()) +
                     " sliders, the model has " + std::to_string(modifiers_.size()));
  for (std::size_t j = 0; j < p.local.size(); ++j)
    if (!(std::abs(p.local[j]) <= 1.0))
      throw RangeError("local slider " + modifiers_[j].name + " = " + std::to_string(p.local[j]) +
                       " is outside [-1, 1]");
  const auto macro = macro_targets(p.macro);  // checks the macro ranges
  V = library_.base_vertices();
  for (const auto& t : macro) library_.add_scaled(library_.id(t.name), t.weight, V);
  for (std::size_t j = 0; j < p.local.size(); ++j) {
    const double s = p.local[j];
    if (s == 0.0) continue;
    for (int id : s < 0 ? resolved_[j].lower : resolved_[j].upper) library_.add_scaled(id, std::abs(s), V);
  }
}

MatrixX3d BodyModel::compose(const BodyParams& p) const {
  MatrixX3d V;
  compose(p, V);
  return V;
}

}  // namespace mnk::makehuman
