// Definition of the opaque model handle (internal).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi/guard.h"
#include "model/model_file.h"
#include "model/shape_model.h"

struct mnk_model {
  explicit mnk_model(mnk::model::ModelFile f) : file(std::move(f)) {}
  mnk::model::ModelFile file;
  // Parsed at open (the section is small), so the queries below need no lazy state.
  std::vector<std::pair<std::string, std::string>> provenance;
  // Loaded at open when the file holds one (section "model.size_items"); null otherwise. Shared
  // with every mnk_synth made from this model, so either may be freed first.
  std::shared_ptr<const mnk::model::ShapeModel> shape;
};

namespace mnk::capi {

// The model's shape model; InvalidInputError when model is NULL or its file holds none.
inline const model::ShapeModel& shape_of(const mnk_model* m) {
  if (!require(m, "model")->shape)
    throw InvalidInputError("model file '" + m->file.name() +
                            "' holds no shape model (no section model.size_items); build one with mnk_model_build");
  return *m->shape;
}

// An mnk_gender value; InvalidInputError naming the value otherwise.
inline model::Gender to_gender(int gender) {
  if (gender != 0 && gender != 1)
    throw InvalidInputError("gender " + std::to_string(gender) + " is not an mnk_gender (MNK_GENDER_FEMALE = 0, MNK_GENDER_MALE = 1)");
  return static_cast<model::Gender>(gender);
}

}  // namespace mnk::capi
