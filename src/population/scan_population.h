// A population file from a folder of body scans (issue 18): every scan listed in people.csv
// is fitted with the scan fitter (scan/scan_fitter.h) and written as a record in template
// topology, so that `manikin build` makes a model from a company's own scans exactly as from
// the ANSUR II fits.
//
// people.csv: a header row `file,gender,age[,item...]`, then one row per scan: the file name
// inside the scans folder, `female` or `male`, the age in years, and any measured items
// (ids of the tape, e.g. stature, hip_circumference; mm / kg), empty where not measured. The
// model build uses these values as the bodies' sizes and the tape's value where one is empty.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "scan/scan_fitter.h"

namespace mnk::population {

struct ScanPerson {
  std::string file;
  bool male = false;
  double age_years = 0;
  std::vector<double> items;  // one per ScanPeople::items, NaN when empty
};

struct ScanPeople {
  std::vector<std::string> items;
  std::vector<ScanPerson> people;
};

// ParseError ("name:LINE: ...") on a malformed row, an unknown gender, an age outside
// [1, 90], a duplicate file, a non-finite value; InvalidInputError for a header without
// file, gender and age first.
ScanPeople parse_scan_people(std::string_view text, std::string_view name);

struct ScanFailure {
  std::string file;
  std::string message;
};

struct ScanPopulationSummary {
  std::size_t total = 0, fitted = 0;
  std::vector<ScanFailure> failures;
  double seconds = 0;
};

// Fits every listed scan and writes `output` (replacing it). Scans that cannot be read or
// fail the fit are left out and listed in the summary; the build goes on.
// progress(done, total) returns false to stop (CancelledError after the file is finished).
ScanPopulationSummary build_scan_population(const scan::ScanFitter& fitter, const std::string& scans_dir,
                                            const ScanPeople& people, const std::string& output,
                                            const std::function<bool(std::size_t, std::size_t)>& progress = {});

}  // namespace mnk::population
