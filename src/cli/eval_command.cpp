// manikin eval --ansur DIR --out DIR [--population FILE] [--shared DIR] [--subjects N] [--gender female|male|both] [--seed N]
//              [--scenarios a,b,c,d] [--pca-rank N] [--pca-bodies N]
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
  const std::string usage =
      "manikin eval --ansur DIR --out DIR [--population FILE] [--shared DIR] [--subjects N] [--gender female|male|both] [--seed N] "
      "[--scenarios a,b,c,d] [--pca-rank N] [--pca-bodies N] [--model FILE [--ablations]]";
  std::string ansur, out, population, shared, model;
  mnk_eval_options o = MNK_EVAL_OPTIONS_INIT;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string v;
    auto value = [&](std::string& dst) {
      if (++i == args.size()) return false;
      dst = args[i];
      return true;
    };
    if (a == "--help") {
      std::printf("usage: %s\n\nEvaluates the baselines on the ANSUR II test split: scenarios (a) all 27 items, (b) gender +\n"
                  "stature + weight, (c) + age, chest, waist, hip, (d) 5 items drawn per person from --seed. Writes\n"
                  "eval_metrics.csv, eval_latency.csv and eval_summary.md into --out. Without --population only\n"
                  "the OLS baseline runs. --shared defaults to DIR/../.. of --ansur. --model adds the synthesis of that\n"
                  "model file (\"manikin\"); --ablations adds its local-average completion, unrefined and linear-blend\n"
                  "variants.\n", usage.c_str());
      return kOk;
    } else if (a == "--ansur") {
      if (!value(ansur)) return usage_error("eval", "--ansur needs a folder", usage);
    } else if (a == "--out") {
      if (!value(out)) return usage_error("eval", "--out needs a folder", usage);
    } else if (a == "--population") {
      if (!value(population)) return usage_error("eval", "--population needs a file", usage);
    } else if (a == "--shared") {
      if (!value(shared)) return usage_error("eval", "--shared needs a folder", usage);
    } else if (a == "--subjects") {
      if (!value(v) || !parse_uint(v, o.subjects)) return usage_error("eval", "--subjects needs a count", usage);
    } else if (a == "--gender") {
      if (!value(v)) return usage_error("eval", "--gender needs female, male or both", usage);
      if (v == "female") o.genders = MNK_EVAL_GENDERS_FEMALE;
      else if (v == "male") o.genders = MNK_EVAL_GENDERS_MALE;
      else if (v == "both") o.genders = MNK_EVAL_GENDERS_BOTH;
      else return usage_error("eval", "--gender must be female, male or both, not '" + v + "'", usage);
    } else if (a == "--seed") {
      if (!value(v) || !parse_uint64(v, o.seed)) return usage_error("eval", "--seed needs a non-negative integer", usage);
    } else if (a == "--scenarios") {
      if (!value(v) || !parse_scenarios(v, o.scenarios))
        return usage_error("eval", "--scenarios needs a comma-separated list of a, b, c, d", usage);
    } else if (a == "--pca-rank") {
      if (!value(v) || !parse_uint(v, o.pca_rank) || o.pca_rank == 0)
        return usage_error("eval", "--pca-rank needs a count >= 1", usage);
    } else if (a == "--model") {
      if (!value(model)) return usage_error("eval", "--model needs a file", usage);
    } else if (a == "--ablations") {
      o.synth_ablations = 1;
    } else if (a == "--pca-bodies") {
      if (!value(v) || !parse_uint(v, o.pca_max_bodies)) return usage_error("eval", "--pca-bodies needs a count", usage);
    } else {
      return usage_error("eval", "unexpected argument '" + a + "'", usage);
    }
  }
  if (ansur.empty() || out.empty()) return usage_error("eval", "needs --ansur and --out", usage);
  o.ansur_dir = ansur.c_str();
  o.out_dir = out.c_str();
  if (!population.empty()) o.population_path = population.c_str();
  if (!shared.empty()) o.shared_dir = shared.c_str();
  if (!model.empty()) o.model_path = model.c_str();
  if (o.synth_ablations && model.empty()) return usage_error("eval", "--ablations needs --model", usage);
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
