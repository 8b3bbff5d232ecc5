// C API of the accuracy evaluation (include/manikin/eval.h).
#include "manikin/eval.h"

#include <chrono>
#include <cstddef>
#include <string>

#include "capi/guard.h"
#include "eval/baselines.h"
#include "eval/evaluation.h"
#include "eval/report.h"
#include "eval/synth_method.h"
#include "model/model_file.h"
#include "model/model_store.h"

using mnk::capi::guard;
using mnk::capi::require;

// A version-1 struct ends before model_path.
constexpr std::initializer_list<std::size_t> kEvalOptionsOlderSizes = {offsetof(mnk_eval_options, model_path)};

int mnk_eval_options_init(mnk_eval_options* opts, uint32_t version) {
  return mnk::capi::init_struct(__func__, opts, "opts", version, MNK_EVAL_OPTIONS_VERSION, "mnk_eval_options",
                                mnk_eval_options MNK_EVAL_OPTIONS_INIT, kEvalOptionsOlderSizes);
}

int mnk_eval_run(mnk_eval_summary* out, const mnk_eval_options* options) {
  return guard(__func__, [&] {
    require(options, "options");
    const auto t0 = std::chrono::steady_clock::now();
    const mnk_eval_options o = mnk::capi::options_or_defaults(options, MNK_EVAL_OPTIONS_VERSION, "mnk_eval_options",
                                                              mnk_eval_options MNK_EVAL_OPTIONS_INIT,
                                                              kEvalOptionsOlderSizes);
    require(o.ansur_dir, "options->ansur_dir");
    require(o.out_dir, "options->out_dir");
    if ((o.scenarios & MNK_EVAL_SCENARIOS_ALL) == 0 || (o.scenarios & ~MNK_EVAL_SCENARIOS_ALL) != 0)
      throw mnk::InvalidInputError("scenarios " + std::to_string(o.scenarios) +
                                   " must be a non-empty set of MNK_EVAL_SCENARIO_* bits");
    if (o.genders != MNK_EVAL_GENDERS_BOTH && o.genders != MNK_EVAL_GENDERS_FEMALE && o.genders != MNK_EVAL_GENDERS_MALE)
      throw mnk::InvalidInputError("genders " + std::to_string(o.genders) + " is not an MNK_EVAL_GENDERS_* value");
    if (o.population_path && o.pca_rank < 1) throw mnk::InvalidInputError("pca_rank must be >= 1");

    mnk::eval::EvalOptions e;
    e.ansur_dir = o.ansur_dir;
    e.subjects = o.subjects;
    e.seed = o.seed;
    e.genders = static_cast<mnk::eval::Genders>(o.genders);
    e.scenarios.clear();
    for (int k = 0; k < mnk::eval::kScenarioCount; ++k)
      if (o.scenarios & (1u << k)) e.scenarios.push_back(static_cast<mnk::eval::Scenario>(k));

    mnk::eval::BaselineSetup b;
    b.ansur_dir = o.ansur_dir;
    b.shared_dir = o.shared_dir ? std::string(o.shared_dir) : b.ansur_dir + "/../..";
    if (o.population_path) b.population_path = o.population_path;
    b.pca.rank = static_cast<int>(o.pca_rank);
    b.pca_max_bodies = o.pca_max_bodies;
    auto owned = mnk::eval::make_baselines(b);
    if (o.model_path) {
      const auto model = mnk::model::load_shape_model(mnk::model::ModelFile::open(o.model_path));
      std::vector<mnk::eval::SynthVariant> variants = mnk::eval::synth_ablation_variants();
      if (!o.synth_ablations) variants.resize(1);
      for (auto& v : variants) owned.push_back(std::make_unique<mnk::eval::SynthMethod>(model, v));
    }
    std::vector<mnk::eval::Method*> methods;
    for (const auto& m : owned) methods.push_back(m.get());

    mnk::eval::EvalProgress progress;
    if (o.progress)
      progress = [&](std::size_t done, std::size_t total) { return o.progress("eval", done, total, o.payload) == 0; };
    const auto report = mnk::eval::run_evaluation(e, methods, progress);
    mnk::eval::write_report(report, o.out_dir);
    if (out)
      *out = mnk_eval_summary{static_cast<uint32_t>(report.subjects), static_cast<uint32_t>(methods.size()),
                              static_cast<uint64_t>(report.rows.size()),
                              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()};
  });
}
