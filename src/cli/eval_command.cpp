// manikin eval --ansur DIR --out DIR [--population FILE] [--shared DIR] [--subjects N] [--gender female|male|both] [--seed N]
//              [--scenarios a,b,c,d] [--pca-rank N] [--pca-bodies N] [--model FILE [--ablations]]
#include <cstdio>
#include <string>

#include "cli_common.h"
#include "manikin/manikin.h"

namespace cli {

namespace {

// "a,c,d" -> MNK_EVAL_SCENARIO_* bits; false on an unknown or empty list.
bool parse_scenarios(const std::string& s, uint32_t& bits) {
  bits = 0;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t comma = s.find(',', start);
    const std::string key = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (key.size() != 1 || key[0] < 'a' || key[0] > 'd') return false;
    bits |= 1u << (key[0] - 'a');
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return bits != 0;
}

}  // namespace

int eval_command(const Args& args) {
  std::string ansur, out, population, shared, model;
  mnk_eval_options o = MNK_EVAL_OPTIONS_INIT;
  bool ablations = false;
  CLI::App app = command_app(
      "eval",
      "Evaluates the baselines on the ANSUR II test split: scenarios (a) all 27 items, (b) gender +\n"
      "stature + weight, (c) + age, chest, waist, hip, (d) 5 items drawn per person from --seed. Writes\n"
      "eval_metrics.csv, eval_latency.csv and eval_summary.md into --out. Without --population only\n"
      "the OLS baseline runs. --model adds the synthesis of that model file (\"manikin\").");
  app.add_option("--ansur", ansur, "the ANSUR II folder")->required();
  app.add_option("--out", out, "the folder for the result files")->required();
  app.add_option("--population", population, "population file: adds the population baselines");
  app.add_option("--shared", shared, "the shared data folder (default: DIR/../.. of --ansur)");
  add_count(app, "--subjects", o.subjects, "test people (default: all)");
  add_choice<int>(app, "--gender", o.genders,
                       {{"female", MNK_EVAL_GENDERS_FEMALE}, {"male", MNK_EVAL_GENDERS_MALE}, {"both", MNK_EVAL_GENDERS_BOTH}},
                       "who is evaluated (default both)");
  add_count(app, "--seed", o.seed, "seed of scenario (d)'s item draw");
  app.add_option_function<std::string>(
         "--scenarios",
         [&](const std::string& v) {
           if (!parse_scenarios(v, o.scenarios))
             throw CLI::ValidationError("--scenarios needs a comma-separated list of a, b, c, d, not '" + v + "'");
         },
         "the scenarios to run (default a,b,c,d)")
      ->type_name("LIST");
  add_count(app, "--pca-rank", o.pca_rank, "rank of the PCA baseline", 1);
  add_count(app, "--pca-bodies", o.pca_max_bodies, "bodies the PCA baseline learns from");
  auto* model_opt = app.add_option("--model", model, "a model file: adds its synthesis (\"manikin\")");
  app.add_flag("--ablations", ablations, "adds the model's local-average completion, unrefined and linear-blend variants")
      ->needs(model_opt);
  if (const auto exit = parse_options(app, args)) return *exit;

  o.ansur_dir = ansur.c_str();
  o.out_dir = out.c_str();
  if (!population.empty()) o.population_path = population.c_str();
  if (!shared.empty()) o.shared_dir = shared.c_str();
  if (!model.empty()) o.model_path = model.c_str();
  o.synth_ablations = ablations ? 1 : 0;
  ProgressBar bar;
  bar.unit = "people";
  o.progress = draw_progress;
  o.payload = &bar;
  mnk_eval_summary s{};
  if (mnk_eval_run(&s, &o) != MNK_OK) return report_failure("evaluation failed");
  std::printf("%u test people, %u methods, %llu metric rows in %.1f s: %s/eval_summary.md, eval_metrics.csv, "
              "eval_latency.csv\n",
              s.subjects, s.methods, static_cast<unsigned long long>(s.rows), s.seconds, out.c_str());
  return kOk;
}

}  // namespace cli
