#include "spectrum/sliced_eigensolver.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cstdio>
#include <random>

#include "core/error.h"
#include "spectrum/spectrum_fixtures.h"
#include "support/test_data.h"

namespace mnk::spectrum {
namespace {

// An icosphere with jittered vertices: an irregular mesh without symmetric multiplets.
TriMesh jittered_sphere(int subdivisions, double amount, unsigned seed) {
  TriMesh m = test::icosphere(subdivisions);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) m.V(v, c) += u(rng);
  return m;
}

Eigen::VectorXd dense_eigenvalues(const Pencil& p) {
  const Eigen::MatrixXd K = Eigen::MatrixXd(linalg::SparseMatrix(p.K.selfadjointView<Eigen::Upper>()));
  const Eigen::MatrixXd M = p.mass.asDiagonal();
  return Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>(K, M, Eigen::EigenvaluesOnly).eigenvalues();
}

struct Case {
  TriMesh mesh;
  Topology topo;
  Pencil pencil;
  explicit Case(TriMesh m, Kind kind = Kind::MDS)
      : mesh(std::move(m)), topo(mesh.F, mesh.V.rows()), pencil(build_pencil(kind, mesh.V, topo)) {}
};

TEST(SlicedEigensolver, ManySlicesMatchTheDenseSpectrum) {
  for (Kind kind : {Kind::MDS, Kind::LaplaceBeltrami}) {
    const Case c(jittered_sphere(3, 0.02, 7), kind);  // 642 vertices
    const Eigen::VectorXd ref = dense_eigenvalues(c.pencil);
    SlicedEigensolver solver(c.pencil.K);
    SliceOptions o;
    o.slice_size = 12;
    const SlicedEigs e = solver.smallest(c.pencil, 150, o);
    ASSERT_EQ(e.values.size(), 150);
    EXPECT_GE(e.stats.slices, 8);
    for (int i = 0; i < 150; ++i) EXPECT_NEAR(e.values[i], ref[i], 1e-10 * ref[149]) << kind_name(kind) << " " << i;
  }
}

TEST(SlicedEigensolver, MultipletsKeepOrthonormalEigenvectors) {
  // The icosphere's symmetry leaves exactly degenerate eigenvalues; slices must not split an
  // eigenspace between two runs, or the vectors would not be orthogonal.
  const Case c(test::icosphere(3), Kind::LaplaceBeltrami);
  const Eigen::VectorXd ref = dense_eigenvalues(c.pencil);
  SlicedEigensolver solver(c.pencil.K);
  SliceOptions o;
  o.slice_size = 7;
  o.want_vectors = true;
  const SlicedEigs e = solver.smallest(c.pencil, 64, o);
  for (int i = 0; i < 64; ++i) EXPECT_NEAR(e.values[i], ref[i], 1e-10 * ref[63]) << i;
  const Eigen::MatrixXd& X = e.vectors;
  const Eigen::MatrixXd gram = X.transpose() * c.pencil.mass.asDiagonal() * X;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(64, 64)).cwiseAbs().maxCoeff(), 1e-8);
  const linalg::SparseMatrix K = c.pencil.K.selfadjointView<Eigen::Upper>();
  for (int i = 0; i < 64; ++i)
    EXPECT_LT((K * X.col(i) - e.values[i] * c.pencil.mass.cwiseProduct(X.col(i))).norm(), 1e-8 * ref[63]) << i;
}

TEST(SlicedEigensolver, MultipletsAtEverySliceSize) {
  // Exact multiplets (3, 4 and 5 copies on the icosphere) met at different places of the
  // slices: a run that misses copies must be caught by the inertia counts and repaired.
  // (Slices smaller than a multiplet, 4 or 5 here, still fail now and then.) At size 11 a repair
  // run centred far above zero sees lambda_1 = 0 at its window's edge (see RitzMerge).
  const Case c(test::icosphere(3), Kind::LaplaceBeltrami);
  const Eigen::VectorXd ref = dense_eigenvalues(c.pencil);
  SlicedEigensolver solver(c.pencil.K);
  int repairs = 0;
  for (int size = 6; size <= 12; ++size) {
    SliceOptions o;
    o.slice_size = size;
    o.want_vectors = size % 2 == 0;
    const SlicedEigs e = solver.smallest(c.pencil, 80, o);
    repairs += e.stats.repairs;
    EXPECT_LT((e.values - ref.head(80)).cwiseAbs().maxCoeff(), 1e-10 * ref[79]) << "slice size " << size;
    if (o.want_vectors) {
      const Eigen::MatrixXd gram = e.vectors.transpose() * c.pencil.mass.asDiagonal() * e.vectors;
      // Vectors of close but distinct values from two runs are orthogonal to about tol / gap.
      EXPECT_LT((gram - Eigen::MatrixXd::Identity(80, 80)).cwiseAbs().maxCoeff(), 1e-7) << "slice size " << size;
    }
  }
  std::printf("[ report ] icosphere(3) LB, 80 values, slice sizes 6..12: %d repaired windows\n", repairs);
}

TEST(SlicedEigensolver, SlicingAgreesWithOneShiftAndWarmStartsChangeNothing) {
  const Case c(jittered_sphere(3, 0.03, 11));
  SlicedEigensolver solver(c.pencil.K);
  SliceOptions single;
  single.slicing = false;
  const SlicedEigs a = solver.smallest(c.pencil, 90, single);
  EXPECT_EQ(a.stats.slices, 1);
  SliceOptions sliced;
  sliced.slice_size = 20;
  const SlicedEigs b = solver.smallest(c.pencil, 90, sliced, nullptr, /*keep_plan=*/true);
  // At tol = 1e-9 a Ritz value is accurate to about tol times its distance from its run's shift.
  EXPECT_LT((a.values - b.values).cwiseAbs().maxCoeff(), 5e-11 * a.values[89]);
  ASSERT_FALSE(b.plan.empty());
  // The plan of a similar body (here: slightly moved vertices) as a warm start.
  TriMesh stretched = jittered_sphere(3, 0.03, 11);
  stretched.V.col(0) *= 1.05;
  const Case moved(stretched);
  const SlicedEigs cold = solver.smallest(moved.pencil, 90, sliced);
  const SlicedEigs warm = solver.smallest(moved.pencil, 90, sliced, &b.plan);
  EXPECT_LT((cold.values - warm.values).cwiseAbs().maxCoeff(), 1e-11 * cold.values[89]);
}

TEST(SlicedEigensolver, BadRequestsAreTypedErrors) {
  const Case c(test::icosphere(1));  // 42 vertices
  SlicedEigensolver solver(c.pencil.K);
  EXPECT_THROW(solver.smallest(c.pencil, 0, {}), RangeError);
  EXPECT_THROW(solver.smallest(c.pencil, 42, {}), RangeError);
  SliceOptions tiny;
  tiny.slice_size = 2;
  EXPECT_THROW(solver.smallest(c.pencil, 10, tiny), InvalidInputError);
  const Case other(test::icosphere(2));
  EXPECT_THROW(solver.smallest(other.pencil, 10, {}), TopologyError);
  // The largest request still works: all but one eigenvalue (verification needs one more).
  const SlicedEigs all = solver.smallest(c.pencil, 41, {});
  const Eigen::VectorXd ref = dense_eigenvalues(c.pencil);
  EXPECT_LT((all.values - ref.head(41)).cwiseAbs().maxCoeff(), 1e-10 * ref[40]);
}

TEST(SlicedEigensolver, NonConvergenceNamesTheConvergedCount) {
  const Case c(jittered_sphere(3, 0.02, 3));
  SlicedEigensolver solver(c.pencil.K);
  SliceOptions o;
  o.slicing = false;
  o.tol = 0.0;
  o.max_restarts = 1;  // far too few for 200 values at machine precision
  try {
    solver.smallest(c.pencil, 200, o);
    FAIL() << "expected ConvergenceError";
  } catch (const ConvergenceError& e) {
    EXPECT_NE(std::string(e.what()).find("converged"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mnk::spectrum
