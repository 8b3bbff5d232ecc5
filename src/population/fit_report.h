// The fit report: per item and split, how far the fitted bodies' measurements are from the
// subjects' ANSUR II values, beside the item's ISO 20685 limit.
#pragma once

#include <string>
#include <vector>

#include "population/population_file.h"

namespace mnk::population {

struct ItemErrorStats {
  std::string item, unit, iso_class;
  double iso_limit = 0;      // 0: none
  std::string split;         // "train", "test" or "all"
  std::size_t n = 0;
  double mean_abs = 0;       // mean |body - ANSUR|
  double p95_abs = 0;        // 95th percentile of |body - ANSUR| (nearest rank)
  double max_abs = 0;
  double bias = 0;           // mean (body - ANSUR)
  double within_limit = 0;   // fraction of subjects with |body - ANSUR| <= limit (NaN without one)
};

// One row per item of the file's header and per split present (train, test), plus "all"
// when both are.
std::vector<ItemErrorStats> item_error_stats(const PopulationFile& file);

// CSV with a header line; Markdown: a table per split with the ISO column and the share of
// subjects within the limit.
std::string format_fit_report_csv(const std::vector<ItemErrorStats>& stats);
std::string format_fit_report_markdown(const std::vector<ItemErrorStats>& stats, const PopulationFile& file);

}  // namespace mnk::population
