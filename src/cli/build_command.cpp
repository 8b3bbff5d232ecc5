// manikin build --population FILE -o MODEL [--shared DIR] [--k N] [--neighbors N] [--dimension N]
//               [--max-per-gender N] [--threads N]
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int build_command(const Args& args) {
  std::string population, output, shared;
  mnk_model_build_options o = MNK_MODEL_BUILD_OPTIONS_INIT;
  CLI::App app = command_app("build",
                             "Builds a shape model from the train split of a population file (manikin population)\n"
                             "and writes it to MODEL, for 'manikin generate --model MODEL'. The defaults are the\n"
                             "built-in model's.");
  app.add_option("--population", population, "population file (manikin population)")->required();
  app.add_option("-o,--output", output, "the model file to write")->required();
  add_shared_dir_option(app, shared);
  add_count(app, "--k", o.spectrum_k, "MDS descriptor length (default " + std::to_string(o.spectrum_k) + ")");
  add_count(app, "--neighbors", o.neighbors, "samples per local space (default " + std::to_string(o.neighbors) + ")");
  add_count(app, "--dimension", o.dimension, "manifold dimension (default 0 = estimated)");
  add_count(app, "--max-per-gender", o.max_samples_per_gender,
            "train bodies per gender (default " + std::to_string(o.max_samples_per_gender) + ", 0 = every one)");
  add_count(app, "--threads", o.threads, "worker threads (default " + std::to_string(o.threads) + ")", 1);
  if (const auto exit = parse_options(app, args)) return *exit;

  ProgressBar bar;
  bar.unit = "steps";
  o.progress = draw_progress;
  o.payload = &bar;
  const int rc = mnk_model_build(population.c_str(), shared_dir(shared).c_str(), output.c_str(), &o);
  end_progress(bar);
  if (rc != MNK_OK) return report_failure("cannot build " + output);
  std::printf("%s: shape model written\n", output.c_str());
  return kOk;
}

}  // namespace cli
