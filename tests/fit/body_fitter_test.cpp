// The fitter's mechanics against a stand-in measurement function (smooth functionals of the
// vertices, NOT anthropometric measurements: those are the measurement module's job).
#include "fit/body_fitter.h"

#include <gtest/gtest.h>

#include <random>

#include "core/error.h"
#include "support/test_data.h"

namespace mnk::fit {
namespace {

using makehuman::BodyModel;

const BodyModel& model() {
  static const BodyModel m(test::shared_dir() + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  return m;
}

// Item 0: height extent (mm); item 1: mean squared horizontal radius (a smooth "size");
// items 2..: fixed random linear functionals of the vertex coordinates (mm).
struct StandIn {
  std::vector<Eigen::VectorXd> weights;
  std::vector<std::vector<int>> vertices;
  explicit StandIn(int linear_items) {
    std::mt19937 rng(11);
    std::uniform_int_distribution<int> vert(0, 13379);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int k = 0; k < linear_items; ++k) {
      std::vector<int> vs;
      Eigen::VectorXd w(3 * 200);
      for (int i = 0; i < 200; ++i) vs.push_back(vert(rng));
      for (int i = 0; i < w.size(); ++i) w[i] = u(rng);
      vertices.push_back(vs);
      weights.push_back(w * (100.0 / 200.0));
    }
  }
  Eigen::VectorXd operator()(const MatrixX3d& V) const {
    Eigen::VectorXd f(2 + static_cast<Eigen::Index>(weights.size()));
    f[0] = (V.col(1).maxCoeff() - V.col(1).minCoeff()) * 100.0;
    f[1] = 1000.0 * (V.col(0).array().square() + V.col(2).array().square()).mean();
    for (std::size_t k = 0; k < weights.size(); ++k) {
      double s = 0;
      for (std::size_t i = 0; i < vertices[k].size(); ++i)
        for (int c = 0; c < 3; ++c) s += weights[k][static_cast<Eigen::Index>(3 * i + c)] * V(vertices[k][i], c);
      f[static_cast<Eigen::Index>(2 + k)] = 100.0 * s;
    }
    return f;
  }
};

FitItems items_for(int m) {
  FitItems it;
  for (int i = 0; i < m; ++i) it.ids.push_back(i == 0 ? "stature" : i == 1 ? "weight" : "item" + std::to_string(i));
  it.scale = Eigen::VectorXd::Constant(m, 4.0);
  it.stature = 0;
  it.weight = 1;
  return it;
}

TEST(BodyFitter, RecoversTheMeasurementsOfABodyInTheSpace) {
  const StandIn standin(10);
  FitOptions opt;
  opt.max_iterations = 20;
  opt.prior_weight = 1e-4;
  const BodyFitter fitter(model(), standin, items_for(12), opt);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> macro(0.3, 0.7), local(-0.4, 0.4);
  for (int subject = 0; subject < 3; ++subject) {
    SubjectFacts facts;
    facts.male = subject % 2 == 0;
    facts.age_years = 20 + 12 * subject;
    facts.dod_race = 1 + subject;
    Eigen::VectorXd truth = fitter.space().neutral();
    for (Eigen::Index j = 0; j < truth.size(); ++j) truth[j] = j < FitSpace::kMacroCount ? macro(rng) : local(rng);
    MatrixX3d V;
    const Eigen::VectorXd y = fitter.evaluate(facts, truth, V);
    const FitResult r = fitter.fit(facts, y);
    const Eigen::VectorXd start_error = (fitter.evaluate(facts, fitter.space().neutral(), V) - y).cwiseAbs();
    const Eigen::VectorXd error = (r.measured - y).cwiseAbs();
    EXPECT_LT(error.maxCoeff(), 2.0) << "subject " << subject << " errors " << error.transpose()
                                     << "\nfrom " << start_error.transpose();
    EXPECT_GT(start_error.maxCoeff(), 20.0);  // the problem was not trivial
    EXPECT_TRUE((r.x.array() >= fitter.space().lower().array()).all());
    EXPECT_TRUE((r.x.array() <= fitter.space().upper().array()).all());
    // The result's body and measurements are those of its coefficients.
    const Eigen::VectorXd again = fitter.evaluate(facts, r.x, V);
    EXPECT_LT((again - r.measured).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT((V - r.V).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE(r.evaluations, 1 + opt.init_iterations + opt.max_iterations);
  }
  // The Jacobians came from a few shared anchors, not one per subject.
  EXPECT_LE(fitter.anchors_computed(), 6u);
}

TEST(BodyFitter, TargetsOutsideTheSpaceStayInBounds) {
  const StandIn standin(2);
  const BodyFitter fitter(model(), standin, items_for(4));
  SubjectFacts facts;
  facts.male = true;
  facts.age_years = 30;
  MatrixX3d V;
  Eigen::VectorXd y = fitter.evaluate(facts, fitter.space().neutral(), V);
  y[0] *= 1.6;  // a 2.8 m tall man: beyond the height slider
  const FitResult r = fitter.fit(facts, y);
  // Unreachable: the fit goes as far as the bounds allow (some sliders end on them) and stops.
  const double neutral_stature = y[0] / 1.6;
  EXPECT_GT(r.measured[0], neutral_stature + 300.0);
  EXPECT_GT(((r.x - fitter.space().lower()).cwiseMin(fitter.space().upper() - r.x)).minCoeff(), -1e-15);
  EXPECT_EQ(((r.x - fitter.space().lower()).cwiseMin(fitter.space().upper() - r.x)).minCoeff(), 0.0);
  EXPECT_TRUE((r.x.array() >= fitter.space().lower().array()).all());
  EXPECT_TRUE((r.x.array() <= fitter.space().upper().array()).all());
}

TEST(BodyFitter, AnInfiniteScaleLeavesAnItemOut) {
  const StandIn standin(6);
  FitItems items = items_for(8);
  items.scale[1] = std::numeric_limits<double>::infinity();  // "weight" is only measured
  FitOptions opt;
  opt.prior_weight = 1e-4;
  opt.max_iterations = 20;
  const BodyFitter fitter(model(), standin, items, opt);
  SubjectFacts facts;
  facts.male = true;
  facts.age_years = 28;
  Eigen::VectorXd truth = fitter.space().neutral();
  truth[FitSpace::kHeight] = 0.6;
  truth.tail(3).setConstant(0.2);
  MatrixX3d V;
  Eigen::VectorXd y = fitter.evaluate(facts, truth, V);
  const double true_weight = y[1];
  y[1] = 1e6;  // nonsense that must not matter
  const FitResult r = fitter.fit(facts, y);
  EXPECT_LT(std::abs(r.measured[1] - true_weight), 0.5 * true_weight);
  for (Eigen::Index i = 0; i < y.size(); ++i)
    if (i != 1) EXPECT_LT(std::abs(r.measured[i] - y[i]), 2.0) << "item " << i;
  items.scale[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(BodyFitter(model(), standin, items), InvalidInputError);  // stature is needed
}

TEST(BodyFitter, BadSetupAndTargetsAreTypedErrors) {
  const StandIn standin(2);
  FitItems bad = items_for(4);
  bad.scale[2] = 0;
  EXPECT_THROW(BodyFitter(model(), standin, bad), InvalidInputError);
  bad = items_for(4);
  bad.scale.resize(3);
  EXPECT_THROW(BodyFitter(model(), standin, bad), InvalidInputError);
  bad = items_for(4);
  bad.weight = 0;
  EXPECT_THROW(BodyFitter(model(), standin, bad), InvalidInputError);
  const BodyFitter fitter(model(), standin, items_for(4));
  EXPECT_THROW(fitter.fit(SubjectFacts{}, Eigen::VectorXd::Zero(3)), RangeError);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(4, 100);
  y[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fitter.fit(SubjectFacts{}, y), RangeError);
  const BodyFitter wrong(model(), [](const MatrixX3d&) { return Eigen::VectorXd::Zero(3); }, items_for(4));
  EXPECT_THROW(wrong.fit(SubjectFacts{}, Eigen::VectorXd::Constant(4, 100)), InternalError);
}

}  // namespace
}  // namespace mnk::fit
