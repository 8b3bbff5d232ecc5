// Builds the small shape model the synthesis tests use, through the C API's mnk_model_build:
// a population of 40 train subjects per gender fitted from ../shared (the C API has no
// per-gender limit, so the population is built with the C++ builder), then a model with
// spectrum_k = 30 and 8 neighbours. About a minute on 2 cores.
// usage: shape_model_fixture OUT.mnk [POPULATION.mnkp]: the population is kept at POPULATION
// (for the CLI test of `manikin build`), else removed; $MANIKIN_TEST_POPULATION: reuse that one.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "makehuman/body_model.h"
#include "manikin/model.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

namespace {

void build_population(const std::string& path) {
  using namespace mnk::population;
  BuildOptions po;
  po.shared_dir = mnk::test::shared_dir();
  po.output = path;
  po.split = SplitChoice::Train;
  po.limit_per_gender = 40;
  po.resume = false;
  po.threads = 2;
  const TapeMeasure tape_female(po.shared_dir, kDefaultDensityFemale), tape_male(po.shared_dir, kDefaultDensityMale);
  const mnk::makehuman::BodyModel body(po.shared_dir + "/data/makehuman-hm08", mnk::makehuman::fitting_modifiers());
  build_population(po, body, tape_female, tape_male);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: %s OUT.mnk [POPULATION.mnkp]\n", argv[0]);
    return 2;
  }
  const char* given = std::getenv("MANIKIN_TEST_POPULATION");
  const bool reuse = given && *given, keep = reuse || argc == 3;
  const std::string population = reuse ? given
                                 : argc == 3 ? argv[2]
                                             : "/tmp/manikin-shape-model-fixture-" + std::to_string(::getpid()) + ".mnkp";
  try {
    if (!reuse || !std::ifstream(population)) build_population(population);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shape_model_fixture: population: %s\n", e.what());
    return 1;
  }
  mnk_model_build_options o = MNK_MODEL_BUILD_OPTIONS_INIT;
  o.spectrum_k = 30;
  o.neighbors = 8;
  const int rc = mnk_model_build(population.c_str(), mnk::test::shared_dir().c_str(), argv[1], &o);
  if (!keep) std::remove(population.c_str());
  if (rc != MNK_OK) {
    std::fprintf(stderr, "shape_model_fixture: %s\n", mnk_error_last()->message);
    return 1;
  }
  return 0;
}
