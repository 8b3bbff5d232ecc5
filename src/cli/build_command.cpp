// manikin build --population FILE -o MODEL [--shared DIR] [--k N] [--neighbors N] [--dimension N]
//               [--max-per-gender N] [--threads N]
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {

int build_command(const Args& args) {
  const std::string usage =
      "manikin build --population FILE -o MODEL [--shared DIR] [--k N] [--neighbors N] [--dimension N] "
      "[--max-per-gender N] [--threads N]";
  std::string population, output, shared;
  mnk_model_build_options o = MNK_MODEL_BUILD_OPTIONS_INIT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](std::string& v) {
      if (++i == args.size()) return false;
      v = args[i];
      return true;
    };
    auto count = [&](uint32_t& out) {
      std::string v;
      return value(v) && parse_uint(v, out);
    };
    if (a == "--help") {
      std::printf("usage: %s\n\nBuilds a shape model from the train split of a population file (manikin population)\n"
                  "and writes it to MODEL, for 'manikin generate --model MODEL'. Defaults (the built-in\n"
                  "model's): --k %u (MDS descriptor length), --neighbors %u (samples per local space),\n"
                  "--dimension 0 (estimated), --max-per-gender %u (0 = every train body), --threads %u.\n",
                  usage.c_str(), o.spectrum_k, o.neighbors, o.max_samples_per_gender, o.threads);
      return kOk;
    } else if (a == "--population") {
      if (!value(population)) return usage_error("build", "--population needs a file", usage);
    } else if (a == "-o" || a == "--output") {
      if (!value(output)) return usage_error("build", "-o needs a file", usage);
    } else if (a == "--shared") {
      if (!value(shared)) return usage_error("build", "--shared needs a folder", usage);
    } else if (a == "--k") {
      if (!count(o.spectrum_k)) return usage_error("build", "--k needs a count", usage);
    } else if (a == "--neighbors") {
      if (!count(o.neighbors)) return usage_error("build", "--neighbors needs a count", usage);
    } else if (a == "--dimension") {
      if (!count(o.dimension)) return usage_error("build", "--dimension needs a count (0 = estimate)", usage);
    } else if (a == "--max-per-gender") {
      if (!count(o.max_samples_per_gender)) return usage_error("build", "--max-per-gender needs a count", usage);
    } else if (a == "--threads") {
      if (!count(o.threads) || o.threads == 0) return usage_error("build", "--threads needs a count >= 1", usage);
    } else {
      return usage_error("build", "unexpected argument '" + a + "'", usage);
    }
  }
  if (population.empty() || output.empty()) return usage_error("build", "needs --population and -o", usage);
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
