// Building a shape model from a set of bodies in template topology (the population file of
// fitted ANSUR II subjects is the first such set): per gender and from the train split only,
// the MDS descriptor of every body, manifold learning, the piecewise RBF map from standardized
// body sizes to shape parameters with kernel and sigma chosen by leave-one-out, and the
// statistics of partial-input completion. Deterministic: the same input and options give the
// same model, whatever the thread count.
#pragma once

#include <functional>
#include <string>

#include "body/template.h"
#include "model/shape_model.h"
#include "population/density.h"
#include "population/population_file.h"

namespace mnk::model {

struct BuildOptions {
  // Defaults = the default model's settings. spectrum_k: MDS descriptor length (thesis: 500;
  // 30 keeps the build of 3,000 bodies near 20 minutes, see docs/model-format.md).
  int spectrum_k = 30;
  int neighbors = 12;            // samples per local space (manifold k)
  int dimension = 0;             // manifold parameters m; 0 = intrinsic-dimension estimate
  double explained_variance = 0.95;
  double basis_tolerance_mm = 0.2;   // sample code accuracy (SampleBasis; 1/10 of the smallest ISO limit)
  // 0 = every train subject; else N spread evenly over the ids (1500: every train woman, half
  // of the train men: the spectra dominate the build time).
  int max_samples_per_gender = 1500;
  int threads = 2;
  double sigma_min = 1e-2, sigma_max = 1e5;  // RBF sigma sweep, in standard deviations
  int sigma_per_decade = 5;
  // The folder holding data/ (optional): its fingerprint (input_digest.h) goes into the
  // provenance as inputs.shared_digest. Not part of build.options (paths differ per machine).
  std::string shared_dir;
  // Body density of each gender's weight item (kg/L; population/density.h calibrated them).
  double density_female = population::kDefaultDensityFemale, density_male = population::kDefaultDensityMale;
};

// Bumped whenever the build's output for the same inputs and options changes (recorded as
// build.revision, so a committed model built by older code is detected).
inline constexpr int kBuilderRevision = 2;


// The options as recorded in the provenance (build.options).
std::string build_options_text(const BuildOptions& options);

// Called with a stage name and progress; return false to cancel (CancelledError).
using BuildProgress = std::function<bool(const std::string& stage, std::size_t done, std::size_t total)>;

// InvalidInputError / RangeError naming the option that is out of its range (build_shape_model
// checks the same first); lets a caller fail before reading a large population.
void check_build_options(const BuildOptions& options);

ShapeModel build_shape_model(const population::PopulationFile& population, const body::Template& tmpl,
                             const BuildOptions& options, const BuildProgress& progress = {});

}  // namespace mnk::model
