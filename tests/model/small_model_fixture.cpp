#include "small_model_fixture.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "body/template.h"
#include "makehuman/body_model.h"
#include "model/model_build.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

namespace mnk::test {

const SmallModel* small_model() {
  static const std::unique_ptr<SmallModel> made = [] {
    std::unique_ptr<SmallModel> sm;
    if (!std::ifstream(makehuman_base_obj())) return sm;
    sm = std::make_unique<SmallModel>();
    try {
      const char* given = std::getenv("MANIKIN_TEST_POPULATION");
      sm->population_path =
          given && *given ? given : "/tmp/manikin-small-model-test-" + std::to_string(::getpid()) + ".mnkp";
      if (!(given && *given) || !std::ifstream(sm->population_path)) {
        population::BuildOptions po;
        po.shared_dir = shared_dir();
        po.output = sm->population_path;
        po.split = population::SplitChoice::Train;
        po.limit_per_gender = 40;
        po.resume = false;
        po.threads = 2;
        const population::TapeMeasure tape_female(po.shared_dir, population::kDefaultDensityFemale),
            tape_male(po.shared_dir, population::kDefaultDensityMale);
        const makehuman::BodyModel body(po.shared_dir + "/data/makehuman-hm08", makehuman::fitting_modifiers());
        population::build_population(po, body, tape_female, tape_male);
      }
      sm->population = population::read_population(sm->population_path);
      if (!(given && *given)) std::remove(sm->population_path.c_str());
      const body::Template t = body::load_template(shared_dir());
      model::BuildOptions mo;
      mo.spectrum_k = 30;
      mo.neighbors = 8;
      const auto start = std::chrono::steady_clock::now();
      sm->model = std::make_shared<model::ShapeModel>(model::build_shape_model(sm->population, t, mo));
      sm->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    } catch (const std::exception& e) {
      sm->error = e.what();
    }
    return sm;
  }();
  return made.get();
}

}  // namespace mnk::test
