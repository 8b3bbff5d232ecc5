#include "reparam/piecewise_rbf.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "reparam/kernel_sweep.h"
#include "reparam/rbf_test_data.h"

namespace mnk::reparam {
namespace {

TEST(PiecewiseRbf, InterpolatesEveryLocalSpaceAtItsCentres) {
  const testdata::Data d = testdata::make(300, 20, 1);
  for (int kc = 0; kc < kKernelCount; ++kc) {
    const RbfKernel kernel = kernel_from_int(kc);
    const PiecewiseRbf f = PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), kernel, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 300; i += 7)
      for (int j = 0; j < 20; ++j) {
        const int c = d.neighbors(i, j);
        worst = std::max(worst, (f.evaluate_in(i, d.U.row(c).transpose()) - d.S.row(c).transpose()).norm());
      }
    EXPECT_LT(worst, 1e-8) << kernel_name(kernel) << " max condition " << f.max_condition();
  }
}

TEST(PiecewiseRbf, ReturnsTheSampleParameterExactlyAtItsBodySizes) {
  const testdata::Data d = testdata::make(200, 12, 2);
  const PiecewiseRbf f = PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), RbfKernel::Gaussian, 1.0);
  for (int i = 0; i < 200; ++i) {
    int space = -1;
    const Eigen::VectorXd s = f.evaluate(d.U.row(i).transpose(), &space);
    EXPECT_EQ(space, i);
    EXPECT_EQ(s, d.S.row(i).transpose());
  }
}

TEST(PiecewiseRbf, StandardizationMakesUnitsIrrelevant) {
  const testdata::Data d = testdata::make(200, 12, 3);
  RowMatrix U2 = d.U;
  U2.col(0) *= 10.0;  // centimetres to millimetres
  U2.col(2).array() += 50.0;
  const PiecewiseRbf a = PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), RbfKernel::InverseMultiquadric, 2.0);
  const PiecewiseRbf b = PiecewiseRbf::fit(RbfProblem::make(U2, d.S, d.neighbors), RbfKernel::InverseMultiquadric, 2.0);
  Eigen::Vector3d u(500.0, 100.0, 2.5), u2 = u;
  u2[0] *= 10.0;
  u2[2] += 50.0;
  EXPECT_LT((a.evaluate(u) - b.evaluate(u2)).norm(), 1e-9);
}

// The setting LOOCV picks generalizes: on held-out body sizes it beats the local space's own
// parameter s_i (the nearest-sample guess) by far.
TEST(PiecewiseRbf, LoocvChoiceBeatsTheNearestSampleOnHeldOutBodySizes) {
  const testdata::Data d = testdata::make(800, 20, 4);
  const testdata::Data held = testdata::make(200, 20, 5);
  const RbfProblem problem = RbfProblem::make(d.U, d.S, d.neighbors);
  SweepOptions o;
  o.per_decade = 3;
  const SweepResult r = sweep_kernels(problem, o);
  const SweepRow& chosen = r.rows[static_cast<std::size_t>(r.best)];
  const PiecewiseRbf f = PiecewiseRbf::fit(problem, chosen.kernel, chosen.sigma);
  double err = 0.0, nearest = 0.0;
  for (int i = 0; i < 200; ++i) {
    int space = -1;
    const Eigen::VectorXd s = f.evaluate(held.U.row(i).transpose(), &space);
    err += (s - held.S.row(i).transpose()).squaredNorm();
    nearest += (d.S.row(space) - held.S.row(i)).squaredNorm();
  }
  std::printf("chosen %s sigma %g: held-out RMS %.4f, nearest sample %.4f\n", kernel_name(chosen.kernel), chosen.sigma,
              std::sqrt(err / 200), std::sqrt(nearest / 200));
  EXPECT_LT(std::sqrt(err / nearest), 0.3);
}

TEST(PiecewiseRbf, RefusesIllConditionedSystems) {
  const testdata::Data d = testdata::make(200, 12, 6);
  try {
    PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), RbfKernel::Gaussian, 1e4);
    FAIL() << "a Gaussian of width 1e4 standard deviations was accepted";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("ill-conditioned"), std::string::npos) << e.what();
  }
  // Repeated body sizes inside a local space make its matrix singular.
  RowMatrix U = d.U;
  U.row(d.neighbors(10, 3)) = U.row(10);
  EXPECT_THROW(PiecewiseRbf::fit(RbfProblem::make(U, d.S, d.neighbors), RbfKernel::Gaussian, 1.0), SolverError);
}

TEST(PiecewiseRbf, RejectsBadInput) {
  const testdata::Data d = testdata::make(50, 8, 7);
  RowMatrix U = d.U;
  U(3, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(RbfProblem::make(U, d.S, d.neighbors), InvalidInputError);
  U = d.U;
  U.col(2).setConstant(4.0);
  EXPECT_THROW(RbfProblem::make(U, d.S, d.neighbors), InvalidInputError);
  EXPECT_THROW(RbfProblem::make(d.U, d.S.topRows(40), d.neighbors), InvalidInputError);
  IndexMatrix nb = d.neighbors;
  nb(4, 2) = 50;
  EXPECT_THROW(RbfProblem::make(d.U, d.S, nb), InvalidInputError);
  nb = d.neighbors;
  std::swap(nb(4, 0), nb(4, 1));
  EXPECT_THROW(RbfProblem::make(d.U, d.S, nb), InvalidInputError);
  const PiecewiseRbf f = PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), RbfKernel::Gaussian, 1.0);
  EXPECT_THROW(f.evaluate(Eigen::Vector2d(1, 2)), InvalidInputError);
  EXPECT_THROW(f.evaluate(Eigen::Vector3d(1, std::numeric_limits<double>::infinity(), 2)), InvalidInputError);
  EXPECT_THROW(PiecewiseRbf::fit(RbfProblem::make(d.U, d.S, d.neighbors), RbfKernel::Gaussian, -1.0), InvalidInputError);
}

}  // namespace
}  // namespace mnk::reparam
