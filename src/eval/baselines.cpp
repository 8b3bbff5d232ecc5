#include "eval/baselines.h"

#include "body/template.h"
#include "eval/ols_baseline.h"
#include "population/density.h"

namespace mnk::eval {

std::shared_ptr<const measure::Tape> make_tape(const body::Template& tmpl, double density_kg_per_litre) {
  return std::make_shared<const measure::Tape>(tmpl.mesh.F, tmpl.mesh.V.rows(), tmpl.landmarks, measure::standard_items(),
                                               measure::DensityModel{density_kg_per_litre});
}

std::vector<std::unique_ptr<Method>> make_baselines(const BaselineSetup& setup) {
  const auto table = io::read_ansur(setup.ansur_dir);
  const auto split = io::read_split(setup.ansur_dir + "/split.csv");
  std::vector<std::unique_ptr<Method>> out;
  out.push_back(std::make_unique<OlsBaseline>(split_subjects(table, split, io::Split::Train)));
  if (!setup.population_path.empty()) {
    const auto tmpl = body::load_template(setup.shared_dir);
    const bool given = setup.body_density > 0;
    const auto bodies = load_training_bodies(setup.population_path, tmpl, table, setup.pca_max_bodies);
    out.push_back(std::make_unique<PcaBaseline>(
        bodies, make_tape(tmpl, given ? setup.body_density : population::kDefaultDensityFemale),
        make_tape(tmpl, given ? setup.body_density : population::kDefaultDensityMale), setup.pca));
  }
  return out;
}

}  // namespace mnk::eval
