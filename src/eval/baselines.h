// The two baselines set up from files: OLS on the ANSUR II train split, the PCA shape model
// on the train bodies of a population file.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "eval/method.h"
#include "eval/pca_baseline.h"

namespace mnk::eval {

struct BaselineSetup {
  std::string ansur_dir;          // the two ANSUR II CSVs and split.csv
  std::string shared_dir;         // holds data/makehuman-hm08 (template and landmarks for the tape)
  std::string population_path;    // empty: no PCA baseline
  std::size_t pca_max_bodies = 2000;  // train bodies the PCA uses at most, spread over the file
  PcaOptions pca;
  double body_density = 0;        // kg/L for the tape's weight; 0: the population's calibrated densities per gender
};

// The standard items' tape on the template, weight = volume x the density.
std::shared_ptr<const measure::Tape> make_tape(const body::Template& tmpl, double density_kg_per_litre);

// OLS first, then PCA when a population file is given. Throws what reading the files throws.
std::vector<std::unique_ptr<Method>> make_baselines(const BaselineSetup& setup);

}  // namespace mnk::eval
