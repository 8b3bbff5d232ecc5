#include "population/fit_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "population/ansur_items.h"

namespace mnk::population {
namespace {

ItemErrorStats stats_of(std::vector<double> diff, double limit) {
  ItemErrorStats s;
  s.n = diff.size();
  if (diff.empty()) return s;
  std::vector<double> a;
  for (double d : diff) {
    s.bias += d;
    a.push_back(std::abs(d));
  }
  s.bias /= static_cast<double>(s.n);
  std::sort(a.begin(), a.end());
  for (double v : a) s.mean_abs += v;
  s.mean_abs /= static_cast<double>(s.n);
  s.max_abs = a.back();
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(s.n)));
  s.p95_abs = a[std::max<std::size_t>(rank, 1) - 1];
  if (limit > 0)
    s.within_limit = static_cast<double>(std::count_if(a.begin(), a.end(), [&](double v) { return v <= limit; })) /
                     static_cast<double>(s.n);
  else
    s.within_limit = std::nan("");
  return s;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::vector<ItemErrorStats> item_error_stats(const PopulationFile& file) {
  std::vector<ItemErrorStats> out;
  const auto& items = file.header.items;
  bool has[2] = {false, false};
  for (const auto& r : file.records) has[static_cast<int>(r.split)] = true;
  for (const char* split : {"train", "test", "all"}) {
    const bool wanted = std::string(split) == "all" ? has[0] && has[1] : has[std::string(split) == "test"];
    if (!wanted) continue;
    for (std::size_t k = 0; k < items.size(); ++k) {
      std::vector<double> diff;
      for (const auto& r : file.records)
        if (std::string(split) == "all" || io::split_name(r.split) == std::string(split))
          diff.push_back(r.measured[k] - r.targets[k]);
      double limit = 0;
      std::string unit = "?", cls = "?";
      for (const auto& item : ansur_items())
        if (item.id == items[k]) limit = item.iso_limit, unit = item.unit, cls = item.iso_class;
      ItemErrorStats s = stats_of(diff, limit);
      s.item = items[k];
      s.unit = unit;
      s.iso_class = cls;
      s.iso_limit = limit;
      s.split = split;
      out.push_back(s);
    }
  }
  return out;
}

std::string format_fit_report_csv(const std::vector<ItemErrorStats>& stats) {
  std::string s = "item,unit,iso_class,iso_limit,split,n,mean_abs,p95_abs,max_abs,bias,within_limit\n";
  for (const auto& r : stats) {
    s += r.item + "," + r.unit + "," + r.iso_class + "," + fmt("%g", r.iso_limit) + "," + r.split + "," +
         std::to_string(r.n) + "," + fmt("%.3f", r.mean_abs) + "," + fmt("%.3f", r.p95_abs) + "," +
         fmt("%.3f", r.max_abs) + "," + fmt("%.3f", r.bias) + "," +
         (std::isnan(r.within_limit) ? std::string("") : fmt("%.4f", r.within_limit)) + "\n";
  }
  return s;
}

std::string format_fit_report_markdown(const std::vector<ItemErrorStats>& stats, const PopulationFile& file) {
  std::string s = "# Fit report\n\n" + std::to_string(file.records.size()) + " fitted subjects" +
                  (file.complete ? "" : " (unfinished file)") + ". |body - ANSUR II| per item; limit = ISO 20685-1 "
                  "maximum allowable error of the item's class.\n\nFile: " + file.header.description + "\n";
  std::string split;
  for (const auto& r : stats) {
    if (r.split != split) {
      split = r.split;
      s += "\n## " + split + " (n = " + std::to_string(r.n) + ")\n\n"
           "| item | unit | ISO class | limit | mean abs | p95 abs | max abs | bias | within limit |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
    }
    s += "| " + r.item + " | " + r.unit + " | " + r.iso_class + " | " + (r.iso_limit > 0 ? fmt("%g", r.iso_limit) : "–") +
         " | " + fmt("%.2f", r.mean_abs) + " | " + fmt("%.2f", r.p95_abs) + " | " + fmt("%.2f", r.max_abs) + " | " +
         fmt("%+.2f", r.bias) + " | " + (std::isnan(r.within_limit) ? std::string("–") : fmt("%.1f%%", 100 * r.within_limit)) +
         " |\n";
  }
  return s;
}

}  // namespace mnk::population
