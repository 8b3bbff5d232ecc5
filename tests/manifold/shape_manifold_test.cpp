#include "manifold/shape_manifold.h"

#include "linalg/sparse_cholesky.h"

#include <gtest/gtest.h>

#include <string>

#include <Eigen/SVD>
#include <limits>

#include "core/error.h"
#include "support/embedding_quality.h"
#include "support/synthetic_manifolds.h"

namespace mnk::manifold {
namespace {

ManifoldOptions options(int k, int m, Centering c = Centering::Sample) {
  ManifoldOptions o;
  o.k = k;
  o.m = m;
  o.centering = c;
  return o;
}

void expect_unrolled(const ShapeManifold& sm, const RowMatrix& truth) {
  const test::AffineFit fit = test::affine_fit(sm.parameters(), truth);
  for (int a = 0; a < 2; ++a) {
    EXPECT_GE(fit.r_squared[a], 0.99) << "axis " << a;
    EXPECT_GE(fit.spearman[a], 0.99) << "axis " << a;
  }
  ::testing::Test::RecordProperty("r2_arc", std::to_string(fit.r_squared[0]));
  ::testing::Test::RecordProperty("r2_height", std::to_string(fit.r_squared[1]));
  std::printf("affine fit: R^2 = %.5f, %.5f; Spearman = %.5f, %.5f\n", fit.r_squared[0], fit.r_squared[1],
              fit.spearman[0], fit.spearman[1]);
}

// The thesis' Fig. 6.2 setting: Swiss roll, N = 800, k = 8, m = 2, noisy samples (0.05 per axis;
// at 0.1 the height axis of this seed reaches R^2 = 0.989 only: see bench/manifold_bench).
TEST(ShapeManifold, UnrollsTheNoisySwissRoll) {
  const test::ManifoldSample roll = test::swiss_roll(800, 0.05, 2014);
  const ShapeManifold sm = ShapeManifold::learn(roll.X, options(8, 2));
  ASSERT_EQ(sm.parameters().rows(), 800);
  ASSERT_EQ(sm.parameters().cols(), 2);
  expect_unrolled(sm, roll.truth);
  // Parameter scale: mean 0, RMS 1 per axis.
  EXPECT_NEAR(sm.parameters().colwise().mean().norm(), 0.0, 1e-10);
  EXPECT_NEAR(sm.parameters().col(0).squaredNorm() / 800, 1.0, 1e-10);
}

TEST(ShapeManifold, UnrollsTheSCurve) {
  const test::ManifoldSample s = test::s_curve(800, 0.01, 77);
  const ShapeManifold sm = ShapeManifold::learn(s.X, options(10, 2));
  expect_unrolled(sm, s.truth);
}

TEST(ShapeManifold, EstimatesTheDimensionOfTheSwissRoll) {
  const test::ManifoldSample roll = test::swiss_roll(800, 0.05, 2014);
  const ShapeManifold sm = ShapeManifold::learn(roll.X, options(12, 0));
  EXPECT_EQ(sm.dimension_estimate().estimate, 2);
  EXPECT_EQ(sm.dimension(), 2);
  const Eigen::VectorXd& ex = sm.dimension_estimate().mean_explained;
  EXPECT_LT(ex[0], 0.95);
  EXPECT_GT(ex[1], 0.95);
  // An overridden m wins over the estimate.
  EXPECT_EQ(ShapeManifold::learn(roll.X, options(12, 3)).dimension(), 3);
}

TEST(ShapeManifold, ReconstructsEverySampleExactly) {
  const test::ManifoldSample roll = test::swiss_roll(800, 0.05, 2014);
  for (bool precompute : {true, false}) {
    ManifoldOptions o = options(8, 2);
    o.precompute_F = precompute;
    const ShapeManifold sm = ShapeManifold::learn(roll.X, o);
    double worst = 0.0;
    for (int i = 0; i < 800; ++i) {
      const Eigen::VectorXd s = sm.parameters().row(i).transpose();
      worst = std::max(worst, (sm.reconstruct(s) - roll.X.row(i).transpose()).norm());
    }
    EXPECT_LE(worst, 1e-10) << "precompute_F = " << precompute;
  }
}

TEST(ShapeManifold, WeightsAreAffineAndReproduceTheReconstruction) {
  const test::ManifoldSample roll = test::swiss_roll(800, 0.05, 2014);
  const ShapeManifold sm = ShapeManifold::learn(roll.X, options(8, 2));
  test::Rng rng(3);
  for (int t = 0; t < 50; ++t) {
    const int i = static_cast<int>(rng.uniform() * 800);
    const int j = sm.neighbors()(i, 1);
    const double a = rng.uniform();
    const Eigen::VectorXd s = (1 - a) * sm.parameters().row(i).transpose() + a * sm.parameters().row(j).transpose();
    const LocalWeights w = sm.weights(s);
    ASSERT_EQ(w.indices.size(), 8u);
    EXPECT_NEAR(w.weights.sum(), 1.0, 1e-12);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
    Eigen::VectorXd sw = Eigen::VectorXd::Zero(2);
    for (int q = 0; q < 8; ++q) {
      x += w.weights[q] * roll.X.row(w.indices[static_cast<std::size_t>(q)]).transpose();
      sw += w.weights[q] * sm.parameters().row(w.indices[static_cast<std::size_t>(q)]).transpose();
    }
    EXPECT_NEAR((x - sm.reconstruct(s)).norm(), 0.0, 1e-10);
    EXPECT_EQ(w.local_space, sm.local_space_of(s));
  }
}

// Held-out points: project onto the manifold, reconstruct, compare with the clean point.
double held_out_rms(Centering c, const test::ManifoldSample& train, const test::ManifoldSample& test_set) {
  const ShapeManifold sm = ShapeManifold::learn(train.X, options(8, 2, c));
  double sum = 0.0;
  for (Eigen::Index i = 0; i < test_set.X.rows(); ++i) {
    const Eigen::VectorXd x = test_set.X.row(i).transpose();
    sum += (sm.reconstruct(sm.project(x)) - test_set.clean.row(i).transpose()).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(test_set.X.rows()));
}

TEST(ShapeManifold, HeldOutReconstructionBesideMeanOffsetVariant) {
  const test::ManifoldSample train = test::swiss_roll(800, 0.05, 2014);
  const test::ManifoldSample held = test::swiss_roll(200, 0.05, 99);
  const double thesis = held_out_rms(Centering::Sample, train, held);
  const double ltsa = held_out_rms(Centering::Mean, train, held);
  std::printf("held-out RMS error vs clean points: sample offset (thesis) %.4f, mean offset (LTSA) %.4f, noise 0.05 per axis\n",
              thesis, ltsa);
  RecordProperty("held_out_rms_sample_offset", std::to_string(thesis));
  RecordProperty("held_out_rms_mean_offset", std::to_string(ltsa));
  // Both must stay near the noise level (0.05 per axis), far below the sample spacing (~1.5).
  EXPECT_LT(thesis, 0.3);
  EXPECT_LT(ltsa, 0.3);
  // The mean-offset variant is not exact at the samples.
  const ShapeManifold lt = ShapeManifold::learn(train.X, options(8, 2, Centering::Mean));
  EXPECT_GT((lt.reconstruct(lt.parameters().row(0).transpose()) - train.X.row(0).transpose()).norm(), 1e-6);
}

TEST(ShapeManifold, ProjectInvertsReconstructAtTheSamples) {
  const test::ManifoldSample roll = test::swiss_roll(400, 0.05, 5);
  const ShapeManifold sm = ShapeManifold::learn(roll.X, options(8, 2));
  for (int i = 0; i < 400; i += 37)
    EXPECT_NEAR((sm.project(roll.X.row(i).transpose()) - sm.parameters().row(i).transpose()).norm(), 0.0, 1e-10);
}

TEST(ShapeManifold, WorksInHighDimension) {
  const test::ManifoldSample roll = test::swiss_roll(800, 0.05, 2014);
  const RowMatrix X = test::embed(roll.X, 100, 9);
  const ShapeManifold sm = ShapeManifold::learn(X, options(8, 2));
  expect_unrolled(sm, roll.truth);
  EXPECT_LE((sm.reconstruct(sm.parameters().row(5).transpose()) - X.row(5).transpose()).norm(), 1e-10);
}

template <class E>
void expect_error(const RowMatrix& X, const ManifoldOptions& o, const char* needle) {
  try {
    ShapeManifold::learn(X, o);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(ShapeManifold, RejectsDegenerateInput) {
  RowMatrix X = test::swiss_roll(100, 0.1, 1).X;
  expect_error<InvalidInputError>(X, options(100, 2), "must lie in [3, N - 1");
  expect_error<InvalidInputError>(X, options(150, 2), "must lie in [3, N - 1");
  expect_error<InvalidInputError>(X, options(8, 8), "must lie in [1, k - 2");
  expect_error<InvalidInputError>(X, options(8, 7), "must lie in [1, k - 2");
  expect_error<InvalidInputError>(X, options(8, -1), "must lie in [1, k - 2");
  RowMatrix D = X;
  D.row(60) = D.row(17);
  expect_error<InvalidInputError>(D, options(8, 2), "samples 17 and 60 are identical");
  RowMatrix Nn = X;
  Nn(42, 1) = std::numeric_limits<double>::quiet_NaN();
  expect_error<InvalidInputError>(Nn, options(8, 2), "row 42, column 1 is not finite");
  // Two far-apart clusters: the neighbour graph is disconnected.
  RowMatrix C = X;
  C.bottomRows(50).array() += 1e4;
  expect_error<SolverError>(C, options(8, 2), "components");
  // Collinear samples cannot span m = 2 directions.
  RowMatrix L(50, 3);
  for (int i = 0; i < 50; ++i) L.row(i) << i, 2.0 * i, -i;
  expect_error<SolverError>(L, options(6, 2), "spans fewer than m = 2");
}

TEST(ShapeManifold, RejectsBadQueries) {
  const ShapeManifold sm = ShapeManifold::learn(test::swiss_roll(200, 0.1, 1).X, options(8, 2));
  EXPECT_THROW(sm.reconstruct(Eigen::VectorXd::Zero(3)), InvalidInputError);
  EXPECT_THROW(sm.reconstruct(Eigen::Vector2d(std::numeric_limits<double>::infinity(), 0)), InvalidInputError);
  EXPECT_THROW(sm.project(Eigen::VectorXd::Zero(2)), InvalidInputError);
}

}  // namespace
}  // namespace mnk::manifold

namespace mnk::manifold {
namespace {

// A 4-dimensional nonlinear manifold in R^40 (x_j = sin(w_j . z + b_j)): k = 20 fills the
// Cholesky factor, so Auto takes Lanczos; both solvers must span the same parameter space.
TEST(ShapeManifold, LanczosAndShiftInvertAgree) {
  test::Rng rng(21);
  const int N = 500, n = 40, d = 4;
  Eigen::MatrixXd W(d, n);
  Eigen::RowVectorXd b(n);
  for (Eigen::Index i = 0; i < W.size(); ++i) W.data()[i] = 0.7 * rng.normal();
  for (int j = 0; j < n; ++j) b[j] = 6.283185307179586 * rng.uniform();
  RowMatrix Z(N, d);
  for (Eigen::Index i = 0; i < Z.size(); ++i) Z.data()[i] = rng.uniform();
  const RowMatrix X = ((Z * W).rowwise() + b).array().sin().matrix();
  ManifoldOptions o = options(20, 4);
  o.eigensolver = Eigensolver::ShiftInvert;
  const ShapeManifold a = ShapeManifold::learn(X, o);
  o.eigensolver = Eigensolver::Lanczos;
  const ShapeManifold l = ShapeManifold::learn(X, o);
  o.eigensolver = Eigensolver::Auto;
  // Auto reads the predicted fill of the factor; only CHOLMOD's analysis predicts a dense one here
  // (the Eigen backend's analysis reports a different count, and Auto keeps shift-invert).
  if (std::string(linalg::SparseCholesky::backend_name()) == "CHOLMOD") {
    EXPECT_EQ(ShapeManifold::learn(X, o).eigensolver_used(), Eigensolver::Lanczos);
  }
  EXPECT_EQ(ShapeManifold::learn(test::swiss_roll(800, 0.05, 2014).X, options(8, 2)).eigensolver_used(),
            Eigensolver::ShiftInvert);
  EXPECT_LT((a.eigenvalues() - l.eigenvalues()).norm(), 1e-8 * a.eigenvalues().norm());
  // Same subspace: the singular values of S_a^T S_l / N are all 1.
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(a.parameters().transpose() * l.parameters() / N).singularValues();
  EXPECT_NEAR(sv.minCoeff(), 1.0, 1e-6);
  EXPECT_NEAR(sv.maxCoeff(), 1.0, 1e-6);
}

}  // namespace
}  // namespace mnk::manifold
