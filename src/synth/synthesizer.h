// A body from body sizes (thesis ch. 8): the given items choose a local space of the shape
// manifold, the missing items are completed, the local RBF map gives the shape parameter, the
// manifold's local weights blend the local space's sample bodies in IIC (the most isometric
// interpolation), and the blend is decoded into vertex positions. An optional refinement then
// moves the requested items onto their values (the conditional-Gaussian code change of
// model/refinement_prior.h).
//
// Thread-safety: a Synthesizer keeps decoder state and is used by one thread at a time; any
// number of synthesizers may share one ShapeModel.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "iic/decode.h"
#include "measure/tape.h"
#include "model/shape_model.h"

namespace mnk::synth {

enum class Completion {
  ConditionalGaussian = 0,  // conditional mean of the gender's body sizes given the inputs
  LocalAverage = 1,         // the thesis: the mean over the chosen local space
};

enum class Blend {
  Iic = 0,     // the thesis: blend the members' IIC and decode (the most isometric interpolation)
  Linear = 1,  // blend vertex positions (the baseline the thesis improves on; fast)
};

struct Request {
  model::Gender gender = model::Gender::Female;
  std::vector<std::pair<std::string, double>> items;  // size item ids and values (mm, kg, years)
  Completion completion = Completion::ConditionalGaussian;
  Blend blend = Blend::Iic;
  // Requested values may lie this fraction of the population range beyond its ends; 0 refuses
  // anything outside [min, max] of the model's samples of that gender.
  double extrapolation = 0.0;
  int refine_iterations = 3;      // 0: the plain thesis pipeline
  // Stop refining when every requested item is within this fraction of its ISO 20685 limit
  // (1 kg for weight).
  double refine_tolerance = 0.2;
};

struct ItemOutcome {
  std::string id;
  bool requested = false;
  double requested_value = 0;  // NaN when not requested
  double target = 0;           // requested or completed value the body aimed at (NaN for gender)
  double achieved = 0;         // measured on the body (NaN when the tape could not take it)
  measure::ItemStatus status = measure::ItemStatus::NotMeasured;
  std::string message;
};

// CPU seconds of the calling thread spent in each stage of synthesize() (Synthesizer's stages
// 1-7 below), so that a slow body shows where its time went.
struct StageSeconds {
  double check = 0, local_space = 0, completion = 0, weights = 0, blend_and_decode = 0, refine = 0, report = 0;
  double total() const { return check + local_space + completion + weights + blend_and_decode + refine + report; }
};

struct Result {
  model::Gender gender = model::Gender::Female;
  MatrixX3d V;                          // #V by 3, mm, Y up, floor at y = 0, facing +Z
  std::vector<ItemOutcome> items;       // every item of the model's item table, in its order
  int local_space = -1;                 // the chosen sample (index within the gender)
  std::vector<int> samples;             // local space members (indices within the gender)
  Eigen::VectorXd weights;              // their blend weights (>= 0, sum 1)
  bool weights_projected = false;       // the manifold's weights extrapolated and were projected
  Eigen::VectorXd parameter;            // shape parameter s
  Eigen::VectorXd sizes;                // completed body sizes (model size item order)
  int refine_iterations = 0;
  StageSeconds stage_cpu;
};

class Synthesizer {
 public:
  // Encodings kept by default: three local spaces of the default 12 members, about 1 MB each
  // (35 MB) on the 13,380-vertex body. A session of similar requests (a slider) blends the
  // same members again and skips their encoding. The cache is least-recently-used, so requests
  // that cycle over more members than it holds find none of theirs.
  static constexpr std::size_t kDefaultCachedEncodings = 36;

  // `cached_encodings`: how many members' IIC encodings to keep between bodies (0: none). The
  // cache changes no result: an encoding is a function of the sample alone.
  explicit Synthesizer(std::shared_ptr<const model::ShapeModel> model,
                       std::size_t cached_encodings = kDefaultCachedEncodings);
  ~Synthesizer();

  // InvalidInputError for an unknown, duplicated or non-finite item (naming it) or for gender
  // among the items; RangeError naming the item and the allowed range when a value is outside.
  Result synthesize(const Request& request);

  // The linear vertex blend of the same local space with the same weights: the baseline the
  // thesis improves on (used by benchmarks and the evaluation).
  MatrixX3d linear_blend(const Result& result) const;

  const model::ShapeModel& model() const { return *model_; }
  // Members whose encoding came from the cache, over this synthesizer's life.
  std::size_t encoding_cache_hits() const { return encoding_hits_; }

  // The stages of synthesize(), in order; each is a function of its inputs (tested on its own in
  // tests/synth/synthesizer_stages_test.cpp).
  struct Checked {
    std::vector<int> given;    // size item indices
    Eigen::VectorXd values;    // their values, in the order of `given`
  };
  // 1. The request checked (the errors of synthesize()).
  Checked check(const Request& request) const;
  // 2. The local space: the sample nearest to the request in standardized given items.
  int choose_local_space(const model::GenderModel& gm, const Checked& in) const;
  // 3. Every size item: the given ones as given, the others completed.
  Eigen::VectorXd complete(const model::GenderModel& gm, const Checked& in, int local_space,
                           Completion completion) const;
  // 4. The shape parameter of the sizes in the local space's RBF map, and the manifold's local
  // weights there, projected onto the simplex.
  struct LocalWeights {
    Eigen::VectorXd parameter;
    std::vector<int> samples;
    Eigen::VectorXd weights;
    bool projected = false;
  };
  LocalWeights local_weights(const model::GenderModel& gm, int local_space, const Eigen::VectorXd& sizes) const;
  // 5. The members' blend (IIC, decoded and placed where their linear blend stands, or linear),
  // soles on the floor.
  MatrixX3d blend_and_decode(const model::GenderModel& gm, const std::vector<int>& members,
                             const Eigen::VectorXd& weights, Blend blend);
  // 6. The adjustment of the body onto the sizes (the refinement of the sample code, see
  // synthesizer.cpp); returns the steps taken. `final_reading` (optional) receives the tape's
  // reading of the returned V over the size items when the refinement's last measurement was
  // of that V, and an empty result otherwise (when a step was taken or undone after it).
  int refine(const model::GenderModel& gm, const Checked& in, const Eigen::VectorXd& sizes, const Request& request,
             MatrixX3d& V, measure::MeasureResult* final_reading = nullptr);
  // 7. Every item of the model measured on V, beside what was asked and aimed at. Items that
  // `known` (optional: a reading of this same V, such as refine()'s final one) holds are taken
  // from it rather than measured again.
  std::vector<ItemOutcome> report(const model::GenderModel& gm, const Checked& in, const Eigen::VectorXd& sizes,
                                  const MatrixX3d& V, const measure::MeasureResult* known = nullptr) const;

 private:
  // Per gender, built once: the tape item of each size item k >= 1 (age, k = 0, has none) and
  // each size item's accuracy scale (its ISO 20685 limit; 1 kg, 1 year).
  struct ItemPlan {
    std::vector<int> tape_items;    // size item k >= 1 -> entry k - 1
    std::vector<double> tolerance;  // per size item
  };
  const ItemPlan& plan(const model::GenderModel& gm) const;
  // The vertex change of a unit item-space step of the refinement, basis^T L J^T (3 #V by q,
  // x0 y0 z0 x1 ...), built on the gender's first refinement: a step then reads this matrix
  // instead of the whole sample basis (measured: docs/synthesis.md).
  const Eigen::MatrixXf& refine_directions(const model::GenderModel& gm);
  // The IIC encodings of `samples` (indices into the model's samples), from the cache or encoded
  // now and cached, the least recently used ones making room.
  std::vector<std::shared_ptr<const iic::Coordinates>> encodings(const std::vector<Eigen::Index>& samples);

  struct CachedEncoding {
    Eigen::Index sample;
    std::shared_ptr<const iic::Coordinates> coords;
  };

  std::shared_ptr<const model::ShapeModel> model_;
  std::size_t cached_encodings_;
  std::vector<CachedEncoding> encodings_;  // least recently used first
  std::size_t encoding_hits_ = 0;
  std::vector<ItemPlan> plans_;  // by model::Gender
  std::vector<Eigen::MatrixXf> refine_directions_;  // by model::Gender; empty until first used
  std::shared_ptr<const iic::IicTopology> topology_;
  iic::Decoder decoder_;
};

}  // namespace mnk::synth
