// C API of the population build (include/manikin/population.h).
#include "manikin/population.h"

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "capi/guard.h"
#include "io/atomic_file.h"
#include "population/scan_population.h"
#include "scan/scan_fitter.h"
#include "io/mesh_io.h"
#include "makehuman/body_model.h"
#include "population/density.h"
#include "population/fit_report.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {
// The size of version 1 of mnk_population_options (before `adjust`).
constexpr std::size_t kOptionsV1Size = offsetof(mnk_population_options, adjust);
}  // namespace

int mnk_population_options_init(mnk_population_options* opts, uint32_t version) {
  return mnk::capi::init_struct(__func__, opts, "opts", version, MNK_POPULATION_OPTIONS_VERSION, "mnk_population_options",
                                mnk_population_options MNK_POPULATION_OPTIONS_INIT, {kOptionsV1Size});
}

double mnk_population_default_density(int male) {
  return male ? mnk::population::kDefaultDensityMale : mnk::population::kDefaultDensityFemale;
}

int mnk_population_build(mnk_population_summary* out, const char* shared_dir, const char* output_path,
                         const mnk_population_options* options) {
  return guard(__func__, [&] {
    require(shared_dir, "shared_dir");
    require(output_path, "output_path");
    const mnk_population_options o = mnk::capi::options_or_defaults(
        options, MNK_POPULATION_OPTIONS_VERSION, "mnk_population_options", mnk_population_options MNK_POPULATION_OPTIONS_INIT,
        {kOptionsV1Size});
    if (o.split != MNK_SPLIT_ALL && o.split != MNK_SPLIT_TRAIN && o.split != MNK_SPLIT_TEST)
      throw mnk::InvalidInputError("split " + std::to_string(o.split) + " is not an MNK_SPLIT_* value");
    if (o.threads < 1 || o.threads > 64)
      throw mnk::InvalidInputError("threads " + std::to_string(o.threads) + " is not in 1..64");
    for (const char* sub : {"/data/ansur2", "/data/makehuman-hm08"})
      if (!std::filesystem::is_directory(std::string(shared_dir) + sub))
        throw mnk::NotFoundError(std::string(shared_dir) + sub + " is not a folder: shared_dir must hold data/ansur2 and "
                                 "data/makehuman-hm08");
    mnk::io::check_can_create(output_path);  // before loading the data and the tape
    const bool given = o.density_kg_per_litre != 0.0;
    const double density_female = given ? o.density_kg_per_litre : mnk::population::kDefaultDensityFemale;
    const double density_male = given ? o.density_kg_per_litre : mnk::population::kDefaultDensityMale;

    mnk::population::BuildOptions b;
    b.shared_dir = shared_dir;
    b.output = output_path;
    b.split = o.split == MNK_SPLIT_TRAIN ? mnk::population::SplitChoice::Train
              : o.split == MNK_SPLIT_TEST ? mnk::population::SplitChoice::Test
                                          : mnk::population::SplitChoice::All;
    b.limit = o.limit;
    b.threads = static_cast<int>(o.threads);
    b.resume = o.resume != 0;
    b.description = "manikin population: MakeHuman hm08 targets fitted to ANSUR II with the measure module's tape; "
                    "body density " + std::to_string(density_female) + " (women), " + std::to_string(density_male) +
                    " (men) kg/L; fit: Huber 2, lambda 1, 20 LM steps";
    if (o.progress)
      b.progress = [&](std::size_t done, std::size_t total) { return o.progress("population", done, total, o.payload) == 0; };
    const mnk::population::TapeMeasure tape_female(b.shared_dir, density_female), tape_male(b.shared_dir, density_male);
    const mnk::makehuman::BodyModel model(b.shared_dir + "/data/makehuman-hm08", mnk::makehuman::fitting_modifiers());
    if (o.adjust) {
      b.adjustment = std::make_shared<const mnk::population::ProtocolAdjustment>(b.shared_dir);
      b.description += "; then adjusted onto every protocol item of the person (population/protocol_adjustment.h)";
    }
    const auto s = mnk::population::build_population(b, model, tape_female, tape_male);
    if (out) *out = mnk_population_summary{s.total, s.skipped, s.fitted, s.seconds};
    // Subjects left out (total - skipped - fitted) are listed beside the output.
    const std::string failed_path = std::string(output_path) + ".failed.csv";
    if (!s.failures.empty()) {
      std::string csv = "subject_id,message\n";
      for (const auto& f : s.failures) {
        std::string m = f.message;
        for (char& c : m)
          if (c == '"' || c == '\n') c = '\'';
        csv += std::to_string(f.subject_id) + ",\"" + m + "\"\n";
      }
      mnk::io::write_file_bytes(failed_path, csv);
    } else {
      std::filesystem::remove(failed_path);
    }
    if (s.cancelled) throw mnk::CancelledError("the progress callback stopped the build; resume it to finish");
  });
}

int mnk_population_report(const char* population_path, const char* csv_path, const char* markdown_path) {
  return guard(__func__, [&] {
    require(population_path, "population_path");
    const auto file = mnk::population::read_population(population_path, true);
    const auto stats = mnk::population::item_error_stats(file);
    if (csv_path) mnk::io::write_file_bytes(csv_path, mnk::population::format_fit_report_csv(stats));
    if (markdown_path) mnk::io::write_file_bytes(markdown_path, mnk::population::format_fit_report_markdown(stats, file));
  });
}

int mnk_population_from_scans(mnk_population_summary* out, const char* shared_dir, const char* scans_dir,
                              const char* people_csv, const char* output_path, const mnk_population_options* options) {
  return guard(__func__, [&] {
    require(shared_dir, "shared_dir");
    require(scans_dir, "scans_dir");
    require(people_csv, "people_csv");
    require(output_path, "output_path");
    const mnk_population_options o = mnk::capi::options_or_defaults(
        options, MNK_POPULATION_OPTIONS_VERSION, "mnk_population_options", mnk_population_options MNK_POPULATION_OPTIONS_INIT,
        {kOptionsV1Size});
    if (o.adjust) throw mnk::InvalidInputError("adjust: scans are fitted to their own surface, not adjusted to a survey");
    if (o.threads < 1 || o.threads > 64)
      throw mnk::InvalidInputError("threads " + std::to_string(o.threads) + " is not in 1..64");
    if (!std::filesystem::is_directory(scans_dir))
      throw mnk::NotFoundError(std::string(scans_dir) + " is not a folder");
    const auto people = mnk::population::parse_scan_people(mnk::io::read_file_bytes(people_csv), people_csv);
    mnk::scan::ScanFitOptions so;
    so.threads = static_cast<int>(o.threads);
    const mnk::scan::ScanFitter fitter(shared_dir, so);
    std::function<bool(std::size_t, std::size_t)> progress;
    if (o.progress)
      progress = [&](std::size_t done, std::size_t total) { return o.progress("scans", done, total, o.payload) == 0; };
    const auto s = mnk::population::build_scan_population(fitter, scans_dir, people, output_path, progress);
    if (out) *out = mnk_population_summary{s.total, 0, s.fitted, s.seconds};
    const std::string failed_path = std::string(output_path) + ".failed.csv";
    if (!s.failures.empty()) {
      std::string csv = "file,message\n";
      for (const auto& f : s.failures) {
        std::string m = f.message;
        for (char& c : m)
          if (c == '"' || c == '\n') c = '\'';
        csv += f.file + ",\"" + m + "\"\n";
      }
      mnk::io::write_file_bytes(failed_path, csv);
    } else {
      std::filesystem::remove(failed_path);
    }
  });
}
