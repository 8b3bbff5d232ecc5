// A small model built from ../shared once per test program: 40 train subjects of each gender
// fitted with the population builder, then the model build on them.
#pragma once

#include <memory>
#include <string>

#include "model/shape_model.h"
#include "population/population_file.h"

namespace mnk::test {

struct SmallModel {
  population::PopulationFile population;
  std::shared_ptr<const model::ShapeModel> model;
  std::string population_path;
  double build_seconds = 0;
  std::string error;  // what went wrong while making it (then model is null)
};

// nullptr when ../shared is not there (callers GTEST_SKIP). Made once; a failure is kept in
// `error` rather than retried by every test. MANIKIN_TEST_POPULATION names an existing
// population file to use instead of fitting one (to iterate quickly).
const SmallModel* small_model();

}  // namespace mnk::test
