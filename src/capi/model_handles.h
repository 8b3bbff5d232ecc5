// Definition of the opaque model handle (internal).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "model/model_file.h"

struct mnk_model {
  explicit mnk_model(mnk::model::ModelFile f) : file(std::move(f)) {}
  mnk::model::ModelFile file;
  // Parsed at open (the section is small), so the queries below need no lazy state.
  std::vector<std::pair<std::string, std::string>> provenance;
};
