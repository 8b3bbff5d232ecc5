// Builds the population file: every chosen ANSUR II subject fitted (fit/body_fitter.h) and
// appended to a .mnkp file (population_file.h). Worker threads fit; the calling thread writes
// records and reports progress. An existing file is resumed: subjects already in it are
// skipped.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fit/body_fitter.h"
#include "population/protocol_adjustment.h"

namespace mnk::population {

enum class SplitChoice { Train, Test, All };

// The fit settings of the population: Huber threshold 2 (in ISO-limit units), 20 LM steps,
// prior weight lambda = 1, the rest FitOptions' defaults.
fit::FitOptions default_fit_options();

struct BuildOptions {
  std::string shared_dir;  // holds data/ansur2 and data/makehuman-hm08
  std::string output;      // the .mnkp path
  SplitChoice split = SplitChoice::All;
  std::size_t limit = 0;   // at most this many subjects of the split (0: all), in file order
  std::size_t limit_per_gender = 0;  // and at most this many of each gender (0: no such limit)
  int threads = 2;         // fitting threads, >= 1
  bool resume = true;      // continue an existing file (false: replace it)
  fit::FitOptions fit = default_fit_options();
  std::string description; // stored in the file header (e.g. the measurement settings)
  // The second stage (issue 15): each fitted body adjusted onto every ANSUR II value of its
  // person that the protocol tape takes (protocol_adjustment.h). Null: the fitted bodies as
  // they are. A body the adjustment would make cross itself stays as fitted (counted). The
  // header's description then begins with kProtocolAdjustedMark.
  std::shared_ptr<const ProtocolAdjustment> adjustment;
  // Called on the calling thread after each record (done of total subjects, counting the
  // skipped ones as done); return false to stop (the file stays resumable).
  std::function<bool(std::size_t done, std::size_t total)> progress;
};

// A subject that could not be fitted (its body could not be measured, or the fit failed):
// it is left out of the file and reported; the build goes on.
struct FitFailure {
  int64_t subject_id = 0;
  std::string message;
};

struct BuildSummary {
  std::size_t total = 0;    // subjects chosen
  std::size_t skipped = 0;  // already in the file
  std::size_t fitted = 0;   // fitted and appended by this run
  std::vector<FitFailure> failures;  // left out by this run, in subject order
  bool cancelled = false;
  // With the adjustment: bodies that reached every target within its tolerance, and bodies
  // kept as fitted because the adjusted one crossed itself.
  std::size_t adjusted_reached = 0, adjustment_refused = 0;
  double seconds = 0;       // wall time of the fitting and writing
};

// measure_female / measure_male return the items of ansur_items() in order, for a body in
// decimetres (the MakeHuman frame); they differ only in the density their weight uses.
// `model`'s modifier names go into the header. Throws what loading, fitting or writing throws.
BuildSummary build_population(const BuildOptions& options, const makehuman::BodyModel& model,
                              const fit::MeasureFn& measure_female, const fit::MeasureFn& measure_male);

// The residual scales the fit uses for ansur_items(): the ISO 20685 limit of each item
// (1 kg for weight, which has none).
fit::FitItems ansur_fit_items();

}  // namespace mnk::population
