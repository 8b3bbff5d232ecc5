#include "eval/synth_method.h"

#include <chrono>
#include <limits>

#include "core/error.h"
#include "measure/items.h"

namespace mnk::eval {

SynthMethod::SynthMethod(std::shared_ptr<const model::ShapeModel> model, SynthVariant variant)
    : model_(std::move(model)), variant_(std::move(variant)), synth_(model_) {}

std::string SynthMethod::description() const {
  std::string s = "manikin synthesis (" + std::to_string(model_->gender(model::Gender::Female).samples.size()) +
                  " + " + std::to_string(model_->gender(model::Gender::Male).samples.size()) + " sample bodies): ";
  s += variant_.completion == synth::Completion::ConditionalGaussian ? "conditional-Gaussian completion"
                                                                       : "local-average completion";
  s += variant_.blend == synth::Blend::Iic ? ", IIC blend" : ", linear vertex blend";
  s += variant_.refine_iterations > 0 ? ", refined (" + std::to_string(variant_.refine_iterations) + " steps)"
                                      : ", no refinement";
  s += "; requests may exceed the sample range by " + std::to_string(static_cast<int>(variant_.extrapolation * 100)) +
       "% of it (people beyond get no body and count as failures)";
  return s;
}

Prediction SynthMethod::predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) {
  check_given(given_items, given_values);
  const auto& items = measure::standard_items();
  synth::Request r;
  r.gender = male ? model::Gender::Male : model::Gender::Female;
  r.completion = variant_.completion;
  r.blend = variant_.blend;
  r.refine_iterations = variant_.refine_iterations;
  r.extrapolation = variant_.extrapolation;
  for (std::size_t j = 0; j < given_items.size(); ++j)
    r.items.emplace_back(items[static_cast<std::size_t>(given_items[j])].id, given_values[static_cast<Eigen::Index>(j)]);
  Prediction p;
  p.values = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(items.size()), std::numeric_limits<double>::quiet_NaN());
  const auto start = std::chrono::steady_clock::now();
  synth::Result res;
  try {
    res = synth_.synthesize(r);
  } catch (const RangeError&) {
    // A person outside even the widened range gets no body: every item counts as a failure.
    ++refused_;
    return p;
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const synth::ItemOutcome& o : res.items)
    for (std::size_t k = 0; k < items.size(); ++k)
      if (items[k].id == o.id && o.status == measure::ItemStatus::Ok) p.values[static_cast<Eigen::Index>(k)] = o.achieved;
  // Age is no measurement: the body stands for the age it was asked for or completed with.
  const int age = model_->size_index("age");
  for (std::size_t k = 0; k < items.size(); ++k)
    if (items[k].id == "age" && age >= 0) p.values[static_cast<Eigen::Index>(k)] = res.sizes[age];
  return p;
}

std::vector<SynthVariant> synth_ablation_variants() {
  std::vector<SynthVariant> v(4);
  v[1].name = "manikin-local";
  v[1].completion = synth::Completion::LocalAverage;
  v[2].name = "manikin-raw";
  v[2].refine_iterations = 0;
  v[3].name = "linear-blend";
  v[3].blend = synth::Blend::Linear;
  return v;
}

}  // namespace mnk::eval
