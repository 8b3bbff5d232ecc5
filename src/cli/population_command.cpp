// manikin population --shared DIR -o FILE [--split train|test|all] [--limit N] [--threads N]
//                    [--restart] [--density KG_PER_L] [--report PREFIX]
// manikin population --scans DIR --people people.csv -o FILE [--shared DIR] [--threads N]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli_common.h"
#include "shared_dir.h"
#include "manikin/manikin.h"

namespace cli {

int population_command(const Args& args) {
  const std::string usage =
      "manikin population --shared DIR -o FILE [--split train|test|all] [--limit N] [--threads N] [--restart] "
      "[--density KG_PER_L] [--report PREFIX]\n   or: manikin population --scans DIR --people people.csv -o FILE "
      "[--shared DIR] [--threads N]";
  std::string shared, output, report, scans, people;
  mnk_population_options o = MNK_POPULATION_OPTIONS_INIT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (++i == args.size()) return false;
      v = args[i];
      return true;
    };
    std::string v;
    if (a == "--help") {
      std::printf("usage: %s\n\nFits every chosen ANSUR II subject and writes the population file. An existing FILE\n"
                  "is resumed (subjects already in it are skipped) unless --restart. --report PREFIX writes\n"
                  "PREFIX.csv and PREFIX.md, the fit report of the file.\n"
                  "With --scans, fits the template to every scan that people.csv lists (header\n"
                  "file,gender,age[,item...]) and writes the population file of those bodies instead.\n", usage.c_str());
      return kOk;
    } else if (a == "--shared") {
      if (!value(shared)) return usage_error("population", "--shared needs a folder", usage);
    } else if (a == "-o" || a == "--output") {
      if (!value(output)) return usage_error("population", "-o needs a file", usage);
    } else if (a == "--scans") {
      if (!value(scans)) return usage_error("population", "--scans needs a folder", usage);
    } else if (a == "--people") {
      if (!value(people)) return usage_error("population", "--people needs a CSV file", usage);
    } else if (a == "--report") {
      if (!value(report)) return usage_error("population", "--report needs a path prefix", usage);
    } else if (a == "--split") {
      if (!value(v)) return usage_error("population", "--split needs train, test or all", usage);
      if (v == "train") o.split = MNK_SPLIT_TRAIN;
      else if (v == "test") o.split = MNK_SPLIT_TEST;
      else if (v == "all") o.split = MNK_SPLIT_ALL;
      else return usage_error("population", "--split must be train, test or all, not '" + v + "'", usage);
    } else if (a == "--limit") {
      if (!value(v) || !parse_uint(v, o.limit)) return usage_error("population", "--limit needs a count", usage);
    } else if (a == "--threads") {
      if (!value(v) || !parse_uint(v, o.threads) || o.threads == 0)
        return usage_error("population", "--threads needs a count >= 1", usage);
    } else if (a == "--density") {
      char* end = nullptr;
      if (!value(v) || (o.density_kg_per_litre = std::strtod(v.c_str(), &end), *end) || v.empty())
        return usage_error("population", "--density needs a number (kg per litre)", usage);
    } else if (a == "--restart") {
      o.resume = 0;
    } else {
      return usage_error("population", "unexpected argument '" + a + "'", usage);
    }
  }
  if (!scans.empty() || !people.empty()) {
    if (scans.empty() || people.empty() || output.empty())
      return usage_error("population", "--scans needs --people and -o", usage);
    ProgressBar bar;
    bar.unit = "scans";
    o.progress = draw_progress;
    o.payload = &bar;
    mnk_population_summary s{};
    const std::string dir = shared_dir(shared);
    const int rc = mnk_population_from_scans(&s, dir.c_str(), scans.c_str(), people.c_str(), output.c_str(), &o);
    end_progress(bar);
    if (rc != MNK_OK) return report_failure("cannot build " + output + " from " + scans);
    std::printf("%s: %llu of %llu scans fitted in %.1f s\n", output.c_str(), static_cast<unsigned long long>(s.fitted),
                static_cast<unsigned long long>(s.total), s.seconds);
    if (s.fitted < s.total) std::printf("the others are listed in %s.failed.csv\n", output.c_str());
    return kOk;
  }
  if (shared.empty() || output.empty()) return usage_error("population", "needs --shared and -o", usage);
  ProgressBar bar;
  o.progress = draw_progress;
  o.payload = &bar;
  mnk_population_summary s{};
  if (mnk_population_build(&s, shared.c_str(), output.c_str(), &o) != MNK_OK)
    return report_failure("cannot build " + output);
  std::printf("%s: %llu subjects (%llu already present, %llu fitted) in %.1f s\n", output.c_str(),
              static_cast<unsigned long long>(s.total), static_cast<unsigned long long>(s.skipped),
              static_cast<unsigned long long>(s.fitted), s.seconds);
  if (s.skipped + s.fitted < s.total)
    std::printf("%llu subjects could not be fitted and were left out: see %s.failed.csv\n",
                static_cast<unsigned long long>(s.total - s.skipped - s.fitted), output.c_str());
  if (!report.empty()) {
    const std::string csv = report + ".csv", md = report + ".md";
    if (mnk_population_report(output.c_str(), csv.c_str(), md.c_str()) != MNK_OK)
      return report_failure("cannot write the fit report " + report);
    std::printf("fit report: %s, %s\n", csv.c_str(), md.c_str());
  }
  return kOk;
}

}  // namespace cli
