// The product evaluated like the baselines: the reparameterized synthesis of a model file
// (synth/synthesizer.h) asked for a body from the given items, which the harness then compares
// with the person's real values. Variants for the evaluation's ablations: completion method,
// refinement on/off, and the linear vertex blend of the same local space (latency baseline).
#pragma once

#include <memory>
#include <string>

#include "eval/method.h"
#include "synth/synthesizer.h"

namespace mnk::eval {

struct SynthVariant {
  std::string name = "manikin";
  synth::Completion completion = synth::Completion::ConditionalGaussian;
  synth::Blend blend = synth::Blend::Iic;
  int refine_iterations = synth::Request{}.refine_iterations;
  // Test people may lie outside the train population's range: the evaluation asks for bounded
  // extrapolation explicitly (a fraction of the range), as a caller would.
  double extrapolation = 0.5;
};

class SynthMethod : public Method {
 public:
  SynthMethod(std::shared_ptr<const model::ShapeModel> model, SynthVariant variant);
  std::string name() const override { return variant_.name; }
  std::string description() const override;
  // A person whose request lies outside the widened range gets NaN values (failures).
  Prediction predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) override;
  std::size_t refused() const { return refused_; }

 private:
  std::size_t refused_ = 0;
  std::shared_ptr<const model::ShapeModel> model_;
  SynthVariant variant_;
  synth::Synthesizer synth_;
};

// The ablation set on one model: "manikin" (conditional-Gaussian completion, IIC, refined),
// "manikin-local" (the thesis' local-average completion), "manikin-raw" (no refinement: the
// plain thesis pipeline) and "linear-blend" (vertex blend of the same samples, refined).
std::vector<SynthVariant> synth_ablation_variants();

}  // namespace mnk::eval
