// Piecewise RBF reparameterization of the shape space by body sizes (thesis eq. 7.5):
//   psi_i(u) = s_i + sum_j w_{i,j} Phi(|u - u_N(j)|),
// one RBF per local space i of the manifold (its neighbourhood N_i), chosen for a query u by
// the sample whose body sizes are nearest. psi_i(u_N(j)) = s_N(j) for every centre, and a
// query equal to u_i returns s_i bit for bit.
//
// Standardization: every body-size item (column of U) is z-scored with its mean and standard
// deviation over all N samples before distances are taken. sigma is therefore measured in
// standard deviations of the items: sigma = 1 means "one population standard deviation".
#pragma once

#include <vector>

#include "manifold/dense_types.h"
#include "manifold/point_index.h"
#include "core/shared_matrix.h"
#include "reparam/local_rbf.h"

namespace mnk::reparam {

// The default limit on the 1-norm condition number of a local RBF matrix: beyond it the weights
// may carry relative errors above ~1e-6 (cond * machine epsilon), and a fit is refused.
constexpr double kDefaultConditionLimit = 1e10;

// z-scoring of body-size items.
struct Standardizer {
  Eigen::RowVectorXd mean, sd;
  // InvalidInputError when an item is constant over the samples.
  static Standardizer of(const Eigen::Ref<const RowMatrix>& U);
  RowMatrix apply(const Eigen::Ref<const RowMatrix>& U) const;
};

// The inputs of a reparameterization, checked and standardized once. The matrices may be views
// of a model file's bytes, or shared with the manifold (a loaded model's S and neighbors are
// its manifold's).
struct RbfProblem {
  SharedMatrix<RowMatrix> Z;            // N by p standardized body sizes
  SharedMatrix<RowMatrix> S;            // N by m shape parameters
  SharedMatrix<IndexMatrix> neighbors;  // N by k local spaces, row i starts with i
  Standardizer standardizer;

  // U  N by p body sizes, S  N by m parameters, neighbors  N by k with row i = (i, ...), all
  // indices in [0, N). InvalidInputError on mismatched sizes, non-finite values, bad indices.
  static RbfProblem make(const Eigen::Ref<const RowMatrix>& U, const Eigen::Ref<const RowMatrix>& S,
                         const Eigen::Ref<const IndexMatrix>& neighbors);
  // Local space i: centre distances and right-hand side F = [s_N(j) - s_i].
  Eigen::MatrixXd distances(int i) const;
  Eigen::MatrixXd values(int i) const;
};

class PiecewiseRbf {
 public:
  // Fits every local space. SolverError (naming the first local space, its condition number and
  // how many exceed the limit) when any RBF matrix has condition > condition_limit.
  static PiecewiseRbf fit(RbfProblem problem, RbfKernel kernel, double sigma,
                          double condition_limit = kDefaultConditionLimit);

  // Everything evaluate() needs, for storing a fitted map in a model file.
  struct State {
    RbfProblem problem;
    RbfKernel kernel = RbfKernel::Gaussian;
    double sigma = 1.0;
    SharedMatrix<RowMatrix> W;  // k by (m N), row-major as stored
    double max_condition = 0.0, mean_loocv = 0.0;
  };
  State state() const { return State{problem_, kernel_, sigma_, W_, max_condition_, mean_loocv_}; }
  // InvalidInputError when the shapes disagree or a value is not finite.
  static PiecewiseRbf from_state(State state);

  // s = psi_i(u) for u of p raw (unstandardized) body sizes; `local_space` receives i if non-NULL.
  Eigen::VectorXd evaluate(const Eigen::Ref<const Eigen::VectorXd>& u, int* local_space = nullptr) const;

  // psi_i(u) of one given local space i (no nearest-sample search, no exact shortcut).
  Eigen::VectorXd evaluate_in(int i, const Eigen::Ref<const Eigen::VectorXd>& u) const;

  RbfKernel kernel() const { return kernel_; }
  double sigma() const { return sigma_; }
  int item_count() const { return static_cast<int>(problem_.Z.cols()); }
  int dimension() const { return static_cast<int>(problem_.S.cols()); }
  const RbfProblem& problem() const { return problem_; }
  double max_condition() const { return max_condition_; }
  double mean_loocv() const { return mean_loocv_; }  // mean over local spaces of eq. 7.6

 private:
  Eigen::RowVectorXd standardize(const Eigen::Ref<const Eigen::VectorXd>& u) const;
  Eigen::VectorXd psi(int i, const Eigen::RowVectorXd& z) const;

  RbfProblem problem_;
  RbfKernel kernel_ = RbfKernel::Gaussian;
  double sigma_ = 1.0;
  // k by (m N): block i = weights of local space i; row-major, the layout of a model file, so
  // that a loaded map uses the file's values in place.
  SharedMatrix<RowMatrix> W_;
  double max_condition_ = 0.0, mean_loocv_ = 0.0;
  manifold::PointIndex index_;
};

}  // namespace mnk::reparam
