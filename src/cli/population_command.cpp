// manikin population --shared DIR -o FILE [--split train|test|all] [--limit N] [--threads N] [--adjust]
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
  std::string shared, output, report, scans, people;
  mnk_population_options o = MNK_POPULATION_OPTIONS_INIT;
  CLI::App app = command_app("population",
                             "Fits every chosen ANSUR II subject and writes the population file. An existing FILE\n"
                             "is resumed (subjects already in it are skipped) unless --restart.\n"
                             "With --scans, fits the template to every scan that people.csv lists (header\n"
                             "file,gender,age[,item...]) and writes the population file of those bodies instead.");
  app.add_option("--shared", shared, "the shared data folder (ANSUR II and MakeHuman)");
  app.add_option("-o,--output", output, "the population file to write or resume")->required();
  auto* scans_opt = app.add_option("--scans", scans, "a folder of scans to fit instead of ANSUR II subjects");
  auto* people_opt = app.add_option("--people", people, "the CSV that lists the scans (with --scans)");
  scans_opt->needs(people_opt);
  people_opt->needs(scans_opt);
  add_choice<int>(app, "--split", o.split, {{"train", MNK_SPLIT_TRAIN}, {"test", MNK_SPLIT_TEST}, {"all", MNK_SPLIT_ALL}},
                  "which subjects (default all)");
  add_count(app, "--limit", o.limit, "at most this many subjects (default 0 = all)");
  add_count(app, "--threads", o.threads, "worker threads", 1);
  add_number(app, "--density", o.density_kg_per_litre, "body density for the weight, kg per litre");
  app.add_flag_callback("--restart", [&] { o.resume = 0; }, "start over instead of resuming FILE");
  app.add_flag_callback("--adjust", [&] { o.adjust = 1; },
                        "after its fit, adjust each body onto every ANSUR II value of its person that the protocol\n"
                        "tape takes (each item in its posture)");
  app.add_option("--report", report, "also write PREFIX.csv and PREFIX.md, the fit report of the file")->type_name("PREFIX");
  if (const auto exit = parse_options(app, args)) return *exit;
  if (!scans.empty()) {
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
  if (shared.empty()) return usage_error("population", "--shared is required (the folder with ANSUR II and MakeHuman)");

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
