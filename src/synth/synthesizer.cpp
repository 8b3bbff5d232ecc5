#include "synth/synthesizer.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "core/cpu_clock.h"
#include "core/error.h"
#include "iic/blend.h"
#include "iic/encode.h"
#include "synth/convex_weights.h"
#include "synth/rigid_align.h"
#include "io/text_scan.h"

namespace mnk::synth {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The accuracy scale of a size item: its ISO 20685 limit (mm), 1 kg for weight, 1 year for age.
double item_tolerance(const model::ShapeModel& m, const std::string& id) {
  for (const auto& item : m.items)
    if (item.id == id) {
      const double limit = measure::iso_limit_mm(item.iso_class);
      return limit > 0 ? limit : 1.0;
    }
  return 1.0;
}

}  // namespace

Synthesizer::Synthesizer(std::shared_ptr<const model::ShapeModel> model, std::size_t cached_encodings)
    : model_(std::move(model)),
      cached_encodings_(cached_encodings),
      topology_(std::make_shared<const iic::IicTopology>(model_->faces, model_->samples.vertex_count())),
      decoder_(topology_) {
  const model::ShapeModel& m = *model_;
  for (const model::GenderModel& gm : m.genders) {
    ItemPlan p;
    for (std::size_t k = 1; k < m.size_items.size(); ++k) p.tape_items.push_back(gm.tape->find_item(m.size_items[k]));
    for (const auto& id : m.size_items) p.tolerance.push_back(item_tolerance(m, id));
    plans_.push_back(std::move(p));
  }
  refine_directions_.resize(m.genders.size());
}

const Synthesizer::ItemPlan& Synthesizer::plan(const model::GenderModel& gm) const {
  return plans_[static_cast<std::size_t>(&gm - model_->genders.data())];
}

Synthesizer::~Synthesizer() = default;

std::vector<std::shared_ptr<const iic::Coordinates>> Synthesizer::encodings(const std::vector<Eigen::Index>& samples) {
  std::vector<std::shared_ptr<const iic::Coordinates>> out(samples.size());
  std::vector<Eigen::Index> missing;
  std::vector<std::size_t> missing_at;
  for (std::size_t j = 0; j < samples.size(); ++j) {
    auto it = std::find_if(encodings_.begin(), encodings_.end(), [&](const CachedEncoding& e) { return e.sample == samples[j]; });
    if (it == encodings_.end()) {
      missing.push_back(samples[j]);
      missing_at.push_back(j);
      continue;
    }
    // Most recently used last; the list is a couple of dozen entries, so rotating is cheap.
    std::rotate(it, it + 1, encodings_.end());
    ++encoding_hits_;
    out[j] = encodings_.back().coords;
  }
  if (missing.empty()) return out;
  // Only the misses need their positions, decoded together (one pass over the basis).
  const std::vector<MatrixX3d> bodies = model_->samples.bodies(missing);
  for (std::size_t i = 0; i < missing.size(); ++i) {
    auto coords = std::make_shared<const iic::Coordinates>(iic::encode(topology_->topology(), bodies[i]));
    out[missing_at[i]] = coords;
    if (cached_encodings_ == 0) continue;
    // Callers hold shared pointers, so dropping an entry never frees an encoding in use.
    if (encodings_.size() >= cached_encodings_) encodings_.erase(encodings_.begin());
    encodings_.push_back({missing[i], std::move(coords)});
  }
  return out;
}

Synthesizer::Checked Synthesizer::check(const Request& request) const {
  const model::ShapeModel& m = *model_;
  const model::GenderModel& gm = m.gender(request.gender);
  if (!(request.extrapolation >= 0 && request.extrapolation <= 0.5))
    throw InvalidInputError("extrapolation must be in [0, 0.5] (a fraction of the population range)");
  if (request.refine_iterations < 0 || request.refine_iterations > 10)
    throw InvalidInputError("refine_iterations must be in [0, 10]");
  if (!(request.refine_tolerance > 0 && request.refine_tolerance <= 1))
    throw InvalidInputError("refine_tolerance must be in (0, 1] (a fraction of each item's ISO 20685 limit)");
  Checked in;
  std::set<int> seen;
  for (const auto& [id, value] : request.items) {
    if (id == "gender")
      throw InvalidInputError("'gender' is not a body size: give it as the request's gender");
    const int k = m.size_index(id);
    if (k < 0) throw NotFoundError("unknown body-size item '" + id + "' (see the model's item list)");
    if (!seen.insert(k).second) throw InvalidInputError("item '" + id + "' is given twice");
    if (!std::isfinite(value)) throw InvalidInputError("item '" + id + "' has a non-finite value");
    const double lo = gm.size_min[k], hi = gm.size_max[k], slack = request.extrapolation * (hi - lo);
    if (value < lo - slack || value > hi + slack)
      throw RangeError(id + " = " + io::format_double(value) + " is outside the range of the model's " +
                       model::gender_name(request.gender) + " population [" + io::format_double(lo) + ", " +
                       io::format_double(hi) + "]" +
                       (slack > 0 ? " widened by " + io::format_double(slack) : std::string()) +
                       "; allow extrapolation to go beyond it");
    in.given.push_back(k);
  }
  in.values.resize(static_cast<Eigen::Index>(in.given.size()));
  for (std::size_t j = 0; j < in.given.size(); ++j) in.values[static_cast<Eigen::Index>(j)] = request.items[j].second;
  return in;
}

int Synthesizer::choose_local_space(const model::GenderModel& gm, const Checked& in) const {
  // The sample nearest to the request in standardized body sizes, over the given items only
  // (all items at their completed means when nothing is given).
  const auto& st = gm.map.problem().standardizer;
  std::vector<int> items = in.given;
  Eigen::VectorXd values = in.values;
  if (items.empty()) {
    values = gm.completion->mean();
    for (Eigen::Index k = 0; k < values.size(); ++k) items.push_back(static_cast<int>(k));
  }
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (Eigen::Index s = 0; s < gm.sizes.rows(); ++s) {
    double d = 0;
    for (std::size_t j = 0; j < items.size(); ++j) {
      const int k = items[j];
      const double z = (gm.sizes(s, k) - values[static_cast<Eigen::Index>(j)]) / st.sd[k];
      d += z * z;
    }
    if (d < best_d) best_d = d, best = static_cast<int>(s);
  }
  return best;
}

MatrixX3d Synthesizer::blend_and_decode(const model::GenderModel& gm, const std::vector<int>& members,
                                        const Eigen::VectorXd& weights, Blend blend) {
  // Members of zero weight (the simplex projection leaves several) take no part.
  std::vector<Eigen::Index> samples;
  std::vector<double> w;
  for (std::size_t j = 0; j < members.size(); ++j) {
    const double wj = weights[static_cast<Eigen::Index>(j)];
    if (wj == 0.0) continue;
    samples.push_back(gm.samples[static_cast<std::size_t>(members[j])]);
    w.push_back(wj);
  }
  MatrixX3d linear = model_->samples.blend(samples, w);
  if (blend == Blend::Linear) {
    linear.col(1).array() -= linear.col(1).minCoeff();
    return linear;
  }
  const std::vector<std::shared_ptr<const iic::Coordinates>> coords = encodings(samples);
  std::vector<const iic::Coordinates*> ptrs;
  for (const auto& c : coords) ptrs.push_back(c.get());
  const iic::Coordinates blended = iic::blend(ptrs, w);
  // The decode is defined up to a rigid motion: put it where the linear blend of the same
  // bodies stands, then its soles on the floor.
  // SVD orthonormalization: on blends of sample bodies it keeps the blended edge lengths 4x
  // better than QR (bench/iic_blend_eval: mean relative length error 0.25% against 1-2%).
  iic::DecodeOptions options;
  options.orthonormalization = iic::Orthonormalization::SVD;
  MatrixX3d V = align_rigidly(decoder_.decode(blended, options), linear);
  V.col(1).array() -= V.col(1).minCoeff();
  return V;
}

Eigen::VectorXd Synthesizer::complete(const model::GenderModel& gm, const Checked& in, int local_space,
                                      Completion completion) const {
  if (completion == Completion::ConditionalGaussian) return gm.completion->complete(in.given, in.values);
  // The thesis: the mean of the local space's members, the given items as given.
  const auto row = gm.manifold.neighbors().row(local_space);
  Eigen::VectorXd sizes = Eigen::VectorXd::Zero(gm.sizes.cols());
  for (Eigen::Index j = 0; j < row.size(); ++j) sizes += gm.sizes.row(row[j]).transpose();
  sizes /= static_cast<double>(row.size());
  for (std::size_t j = 0; j < in.given.size(); ++j) sizes[in.given[j]] = in.values[static_cast<Eigen::Index>(j)];
  return sizes;
}

Synthesizer::LocalWeights Synthesizer::local_weights(const model::GenderModel& gm, int local_space,
                                                     const Eigen::VectorXd& sizes) const {
  LocalWeights out;
  out.parameter = gm.map.evaluate_in(local_space, sizes);
  const manifold::LocalWeights lw = gm.manifold.weights_in(local_space, out.parameter);
  out.samples = lw.indices;
  out.weights = project_to_simplex(lw.weights);
  out.projected = (lw.weights.array() < 0).any();
  return out;
}

namespace {

// The refinement (stage 6): the minimum-Mahalanobis change of the body's sample code (the
// gender's code covariance) that moves the requested items onto their values (variance
// (0.1 tolerance)^2) and the unrequested ones toward their completed values (variance: their
// conditional variance given the request). Unrequested items thus move as the population's
// correlations with the requested ones imply, and no further than their own spread allows.
// The whole change stays within kMaxChange = 6 population standard deviations (Mahalanobis)
// of the blend (bench: manikin eval --scenarios b,d on 100 people; 3 left the requested items
// of (d) 9.6 mm off on average, 6 leaves 5.8 mm), so a request the samples cannot reach (beyond
// their range, or an item whose survey definition the tape does not follow) bends the body only
// so far; a step after which the tape cannot take a requested item any more is undone and ends
// the refinement. The change is L J^T Y for an item-space vector Y, so its length is
// sqrt(Y^T (J L J^T) Y).
constexpr double kMaxChange = 6.0;
constexpr double kUnrequestedPull = 0.5;

// The items one step pulls on (indices into the plan's tape items), their residuals (target -
// measured) and variances; done when every requested item is within its tolerance.
struct RefineTargets {
  std::vector<Eigen::Index> active;
  std::vector<double> residual, variance;
  bool done = true;
};

RefineTargets refine_targets(const measure::MeasureResult& mr, const std::vector<bool>& given,
                             const std::vector<double>& tolerance, const Eigen::VectorXd& sizes,
                             const Eigen::VectorXd& cond_sd, double refine_tolerance) {
  RefineTargets t;
  for (std::size_t q = 0; q < mr.results.size(); ++q) {
    const std::size_t k = q + 1;
    const auto& res = mr.results[q];
    if (res.status != measure::ItemStatus::Ok) continue;
    const double tol = tolerance[k] * refine_tolerance;
    const double r = sizes[static_cast<Eigen::Index>(k)] - res.value;
    if (given[k] && std::abs(r) > tol) t.done = false;
    // Unrequested items: pulled toward their completed value (the conditional mean, the best
    // estimate) with half their conditional spread, but no tighter than their ISO limit.
    const double sd = given[k] ? 0.1 * tol : std::max(tolerance[k], kUnrequestedPull * cond_sd[static_cast<Eigen::Index>(k)]);
    if (!(sd > 0)) continue;
    t.active.push_back(static_cast<Eigen::Index>(q));
    t.residual.push_back(r);
    t.variance.push_back(sd * sd);
  }
  return t;
}

// The item-space step for the targets (all, or the requested ones only), by the item-space solve
// (J L J^T + S) y = r; a vector over all q tape items.
Eigen::VectorXd refine_step(const model::GenderModel& gm, const RefineTargets& t, const std::vector<bool>& given,
                            Eigen::Index q_all, bool requested_only) {
  const auto na = static_cast<Eigen::Index>(t.active.size());
  std::vector<Eigen::Index> use;
  for (Eigen::Index a = 0; a < na; ++a)
    if (!requested_only || given[static_cast<std::size_t>(t.active[static_cast<std::size_t>(a)]) + 1]) use.push_back(a);
  const auto nu = static_cast<Eigen::Index>(use.size());
  Eigen::VectorXd step = Eigen::VectorXd::Zero(q_all);
  if (nu == 0) return step;
  Eigen::MatrixXd A(nu, nu);
  Eigen::VectorXd r(nu);
  for (Eigen::Index i = 0; i < nu; ++i) {
    const auto ai = static_cast<std::size_t>(use[static_cast<std::size_t>(i)]);
    r[i] = t.residual[ai];
    for (Eigen::Index j = 0; j < nu; ++j)
      A(i, j) = gm.refine.JLJt(t.active[ai], t.active[static_cast<std::size_t>(use[static_cast<std::size_t>(j)])]);
    A(i, i) += t.variance[ai];
  }
  const Eigen::VectorXd y = A.ldlt().solve(r);
  for (Eigen::Index i = 0; i < nu; ++i) step[t.active[static_cast<std::size_t>(use[static_cast<std::size_t>(i)])]] = y[i];
  return step;
}

// The largest t in (0, 1] with |Y + t step| <= kMaxChange in the J L J^T norm (a quadratic in t).
double refine_step_bound(const model::GenderModel& gm, const Eigen::VectorXd& Y, const Eigen::VectorXd& step) {
  const Eigen::VectorXd Ms = gm.refine.JLJt * step;
  const double aa = step.dot(Ms), bb = 2.0 * Y.dot(Ms), cc = Y.dot(gm.refine.JLJt * Y) - kMaxChange * kMaxChange;
  double t = 1.0;
  if (aa > 0 && aa + bb + cc > 0) t = std::clamp((-bb + std::sqrt(std::max(0.0, bb * bb - 4 * aa * cc))) / (2 * aa), 0.0, 1.0);
  return t;
}

}  // namespace

const Eigen::MatrixXf& Synthesizer::refine_directions(const model::GenderModel& gm) {
  Eigen::MatrixXf& D = refine_directions_[static_cast<std::size_t>(&gm - model_->genders.data())];
  // basis^T (L J^T): 3 #V by q, 1/16 of the basis' size at q = 25 items.
  if (D.size() == 0) D = model_->samples.basis.matrix().transpose() * gm.refine.LJt.cast<float>();
  return D;
}

int Synthesizer::refine(const model::GenderModel& gm, const Checked& in, const Eigen::VectorXd& sizes,
                        const Request& request, MatrixX3d& V, measure::MeasureResult* final_reading) {
  if (final_reading) *final_reading = measure::MeasureResult{};
  const model::ShapeModel& m = *model_;
  const ItemPlan& p = plan(gm);
  std::vector<bool> given(m.size_items.size(), false);
  for (int k : in.given) given[static_cast<std::size_t>(k)] = true;
  const Eigen::VectorXd cond_sd = gm.completion->conditional_sd(in.given);
  const auto q_all = static_cast<Eigen::Index>(p.tape_items.size());
  auto length = [&](const Eigen::VectorXd& v) { return std::sqrt(std::max(0.0, v.dot(gm.refine.JLJt * v))); };
  Eigen::VectorXd Y = Eigen::VectorXd::Zero(q_all);
  MatrixX3d before_step;
  int steps = 0;
  for (int it = 0; it < request.refine_iterations; ++it) {
    measure::MeasureResult mr = gm.tape->measure(V, p.tape_items);
    // Every exit below but the undone step leaves V as just measured: the report reuses the reading.
    auto keep_reading = [&] {
      if (final_reading) *final_reading = std::move(mr);
    };
    bool lost = false;
    for (std::size_t q = 0; q < p.tape_items.size(); ++q)
      if (given[q + 1] && mr.results[q].status != measure::ItemStatus::Ok) lost = true;
    if (lost) {
      if (it > 0) {
        V = before_step;
        steps = it - 1;
      } else {
        keep_reading();
      }
      break;  // the final measurement reports what the tape cannot take
    }
    const RefineTargets targets = refine_targets(mr, given, p.tolerance, sizes, cond_sd, request.refine_tolerance);
    if ((targets.done && it > 0) || targets.active.empty()) {
      keep_reading();
      break;
    }
    // The requested items come first: when the full step would leave the bound, the step
    // serves the requested items alone, and is shortened to the bound if even that leaves it.
    Eigen::VectorXd step = refine_step(gm, targets, given, q_all, false);
    if (length(Y + step) > kMaxChange) step = refine_step(gm, targets, given, q_all, true);
    const double t = refine_step_bound(gm, Y, step);
    if (!(t > 1e-3)) {  // the change has reached its bound
      keep_reading();
      break;
    }
    Y += t * step;
    // Apply: the code change L J^T (t step) mapped to vertices by the sample basis.
    before_step = V;
    const Eigen::VectorXf change = refine_directions(gm) * (t * step).cast<float>();  // 3 #V: x0 y0 z0 x1 ...
    V += Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(change.data(), V.rows(), 3)
             .cast<double>();
    V.col(1).array() -= V.col(1).minCoeff();
    steps = it + 1;
  }
  return steps;
}

std::vector<ItemOutcome> Synthesizer::report(const model::GenderModel& gm, const Checked& in,
                                             const Eigen::VectorXd& sizes, const MatrixX3d& V,
                                             const measure::MeasureResult* known) const {
  const model::ShapeModel& m = *model_;
  // Measure what `known` lacks; an item's value depends on V alone, so reused values are the
  // ones a new measurement would give.
  std::vector<const measure::ItemResult*> result_of(m.items.size(), nullptr);
  if (known)
    for (std::size_t j = 0; j < known->items.size(); ++j) {
      const auto t = static_cast<std::size_t>(known->items[j]);
      if (t < result_of.size()) result_of[t] = &known->results[j];
    }
  std::vector<int> missing;
  for (std::size_t t = 0; t < m.items.size(); ++t)
    if (!result_of[t]) missing.push_back(static_cast<int>(t));
  const measure::MeasureResult measured = missing.empty() ? measure::MeasureResult{} : gm.tape->measure(V, missing);
  for (std::size_t j = 0; j < missing.size(); ++j) result_of[static_cast<std::size_t>(missing[j])] = &measured.results[j];
  std::vector<ItemOutcome> out;
  for (std::size_t t = 0; t < m.items.size(); ++t) {
    ItemOutcome o;
    o.id = m.items[t].id;
    o.requested_value = kNaN;
    o.target = kNaN;
    const int k = m.size_index(o.id);
    if (k >= 0) o.target = sizes[k];
    for (std::size_t j = 0; j < in.given.size(); ++j)
      if (in.given[j] == k) o.requested = true, o.requested_value = in.values[static_cast<Eigen::Index>(j)];
    const auto& res = *result_of[t];
    o.achieved = res.value;
    o.status = res.status;
    o.message = res.message;
    out.push_back(std::move(o));
  }
  return out;
}

Result Synthesizer::synthesize(const Request& request) {
  Result out;
  StageSeconds& cpu = out.stage_cpu;
  CpuLap lap;
  const model::GenderModel& gm = model_->gender(request.gender);
  const Checked in = check(request);
  out.gender = request.gender;
  lap(cpu.check);
  out.local_space = choose_local_space(gm, in);
  lap(cpu.local_space);
  out.sizes = complete(gm, in, out.local_space, request.completion);
  lap(cpu.completion);
  LocalWeights lw = local_weights(gm, out.local_space, out.sizes);
  out.parameter = std::move(lw.parameter);
  out.samples = std::move(lw.samples);
  out.weights = std::move(lw.weights);
  out.weights_projected = lw.projected;
  lap(cpu.weights);
  out.V = blend_and_decode(gm, out.samples, out.weights, request.blend);
  lap(cpu.blend_and_decode);
  measure::MeasureResult reading;
  out.refine_iterations = refine(gm, in, out.sizes, request, out.V, &reading);
  lap(cpu.refine);
  out.items = report(gm, in, out.sizes, out.V, &reading);
  lap(cpu.report);
  return out;
}

MatrixX3d Synthesizer::linear_blend(const Result& result) const {
  const model::GenderModel& gm = model_->gender(result.gender);
  std::vector<Eigen::Index> samples;
  std::vector<double> w;
  for (std::size_t j = 0; j < result.samples.size(); ++j) {
    samples.push_back(gm.samples[static_cast<std::size_t>(result.samples[j])]);
    w.push_back(result.weights[static_cast<Eigen::Index>(j)]);
  }
  MatrixX3d V = model_->samples.blend(samples, w);
  V.col(1).array() -= V.col(1).minCoeff();
  return V;
}

}  // namespace mnk::synth
