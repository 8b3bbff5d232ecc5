#include "reparam/local_rbf.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "support/synthetic_manifolds.h"

namespace mnk::reparam {
namespace {

// Leave-one-out by refitting without sample l, as eq. 7.6 defines it.
Eigen::MatrixXd brute_force_loo(const Eigen::MatrixXd& R, const Eigen::MatrixXd& F, RbfKernel kernel, double sigma) {
  const Eigen::Index k = R.rows();
  Eigen::MatrixXd E(k, F.cols());
  for (Eigen::Index l = 0; l < k; ++l) {
    std::vector<Eigen::Index> keep;
    for (Eigen::Index a = 0; a < k; ++a)
      if (a != l) keep.push_back(a);
    Eigen::MatrixXd Rs(k - 1, k - 1), Fs(k - 1, F.cols());
    Eigen::RowVectorXd r(k - 1);
    for (Eigen::Index a = 0; a < k - 1; ++a) {
      Fs.row(a) = F.row(keep[static_cast<std::size_t>(a)]);
      r[a] = R(l, keep[static_cast<std::size_t>(a)]);
      for (Eigen::Index b = 0; b < k - 1; ++b) Rs(a, b) = R(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
    }
    const Eigen::MatrixXd W = Eigen::FullPivLU<Eigen::MatrixXd>(rbf_matrix(Rs, kernel, sigma)).solve(Fs);
    Eigen::RowVectorXd phi(k - 1);
    for (Eigen::Index a = 0; a < k - 1; ++a) phi[a] = rbf_value(kernel, r[a], sigma);
    E.row(l) = F.row(l) - phi * W;
  }
  return E;
}

struct Local {
  Eigen::MatrixXd R, F;
};

Local local_problem(int k, std::uint64_t seed) {
  test::Rng rng(seed);
  RowMatrix C(k, 3);
  Eigen::MatrixXd F(k, 2);
  for (int a = 0; a < k; ++a) {
    C.row(a) << rng.normal(), rng.normal(), rng.normal();
    F.row(a) << std::sin(C(a, 0)) + C(a, 1), C(a, 2) * C(a, 0);
  }
  F.rowwise() -= F.row(0);  // offsets from the local space's own sample, as eq. 7.5
  return {pairwise_distances(C), F};
}

TEST(LocalRbf, InterpolatesTheCentres) {
  const Local p = local_problem(20, 1);
  for (int kc = 0; kc < kKernelCount; ++kc) {
    const RbfKernel kernel = kernel_from_int(kc);
    const Eigen::MatrixXd Phi = rbf_matrix(p.R, kernel, 1.0);
    const LocalRbfSolution sol = solve_local_rbf(Phi, p.F);
    ASSERT_LT(sol.condition, 1e8) << kernel_name(kernel);
    EXPECT_LT((Phi * sol.W - p.F).cwiseAbs().maxCoeff(), 1e-9 * p.F.cwiseAbs().maxCoeff()) << kernel_name(kernel);
  }
}

TEST(LocalRbf, RippaEqualsBruteForceLeaveOneOutForEveryKernel) {
  int compared[kKernelCount] = {0};
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Local p = local_problem(20, seed);
    for (int kc = 0; kc < kKernelCount; ++kc) {
      const RbfKernel kernel = kernel_from_int(kc);
      for (double sigma : {0.5, 1.0, 3.0}) {
        const LocalRbfSolution sol = solve_local_rbf(rbf_matrix(p.R, kernel, sigma), p.F);
        if (sol.condition > 1e7) continue;  // comparisons beyond this lose the digits being compared
        const Eigen::MatrixXd brute = brute_force_loo(p.R, p.F, kernel, sigma);
        const double rel = (sol.loo_errors - brute).norm() / brute.norm();
        EXPECT_LT(rel, 1e-8) << kernel_name(kernel) << " sigma " << sigma << " cond " << sol.condition;
        EXPECT_NEAR(sol.loocv, brute.squaredNorm(), 1e-8 * brute.squaredNorm());
        ++compared[kc];
      }
    }
  }
  for (int kc = 0; kc < kKernelCount; ++kc) EXPECT_GE(compared[kc], 3) << kernel_name(kernel_from_int(kc));
}

TEST(LocalRbf, ReportsSingularMatricesAsInfiniteCondition) {
  Local p = local_problem(8, 4);
  // Centres 2 and 5 coincide: two equal rows.
  p.R.row(5) = p.R.row(2);
  p.R.col(5) = p.R.col(2);
  p.R(5, 5) = p.R(2, 2) = p.R(2, 5) = p.R(5, 2) = 0.0;
  const LocalRbfSolution sol = solve_local_rbf(rbf_matrix(p.R, RbfKernel::Gaussian, 1.0), p.F);
  EXPECT_GT(sol.condition, 1e15);
}

}  // namespace
}  // namespace mnk::reparam
