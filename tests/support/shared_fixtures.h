// Read-once data that many test files share: the template body, the fitting body model, the
// committed default model. One definition here, so that test files compiled together (unity
// builds, docs/testing.md) do not each define their own.
#pragma once

#include <memory>
#include <string>

#include "body/template.h"
#include "makehuman/body_model.h"
#include "makehuman/local_modifiers.h"
#include "model/model_file.h"
#include "model/model_store.h"
#include "support/test_data.h"

namespace mnk::test {

// The template body of ../shared (mesh, landmarks, skeleton), loaded once.
inline const body::Template& template_body() {
  static const body::Template t = body::load_template(shared_dir());
  return t;
}

// The MakeHuman body model with the fitting modifiers, loaded once.
inline const makehuman::BodyModel& fitting_body_model() {
  static const makehuman::BodyModel m(shared_dir() + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  return m;
}

#ifdef MANIKIN_SOURCE_DIR
// The committed default model (models/default.mnk), loaded once.
inline std::shared_ptr<const model::ShapeModel> default_model() {
  static const auto m =
      model::load_shape_model(model::ModelFile::open(std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk"));
  return m;
}
#endif

}  // namespace mnk::test
