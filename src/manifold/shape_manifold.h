// The shape manifold of thesis chapter 6: Algorithm 6.1 (parameterization of N samples in R^n
// by m parameters) and Algorithm 6.2 (reconstruction from a parameter), plus the affine weights
// of a reconstruction over its local space (what the synthesis applies to the samples' IIC).
//
// Parameter scale: S is made of the unit eigenvectors of A A^T times sqrt(N), so every
// parameter axis has mean 0 and root-mean-square 1 over the samples. Signs are fixed so that
// each axis' entry of largest magnitude is positive.
#pragma once

#include <vector>

#include "manifold/alignment.h"
#include "manifold/intrinsic_dimension.h"
#include "manifold/local_space.h"
#include "manifold/point_index.h"
#include "core/shared_matrix.h"

namespace mnk::manifold {

struct ManifoldOptions {
  int k = 8;                          // neighbours per local space, the sample included; 3 <= k < N
  int m = 0;                          // parameters; 0 = the intrinsic-dimension estimate; 1 <= m <= k - 2
  double explained_variance = 0.95;   // threshold of the dimension estimate, (0, 1)
  Centering centering = Centering::Sample;
  bool precompute_F = true;           // keep F_i (n by m each: N n m doubles) for reconstruct()
  Eigensolver eigensolver = Eigensolver::Auto;
};

// An affine combination x = sum_j w_j x_{indices[j]}, sum_j w_j = 1.
struct LocalWeights {
  int local_space = -1;      // i: the sample whose parameter is nearest to s
  std::vector<int> indices;  // N_i, k sample indices
  Eigen::VectorXd weights;   // k weights
};

class ShapeManifold {
 public:
  // X  N by n samples (copied), finite, pairwise distinct. Throws InvalidInputError on bad
  // input or options, SolverError on a degenerate neighbourhood or alignment, ConvergenceError
  // if ARPACK does not converge.
  static ShapeManifold learn(const Eigen::Ref<const RowMatrix>& X, const ManifoldOptions& options);

  int sample_count() const { return static_cast<int>(X_.rows()); }
  int descriptor_dimension() const { return static_cast<int>(X_.cols()); }
  int dimension() const { return static_cast<int>(S_.cols()); }
  int neighbors_per_space() const { return static_cast<int>(neighbors_.cols()); }
  Centering centering() const { return centering_; }

  const RowMatrix& samples() const { return X_; }
  const SharedMatrix<RowMatrix>& parameters() const { return S_; }        // N by m
  const SharedMatrix<IndexMatrix>& neighbors() const { return neighbors_; }  // N by k, row i starts with i
  const DimensionEstimate& dimension_estimate() const { return estimate_; }
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }  // lambda_2..lambda_{m+1}
  Eigensolver eigensolver_used() const { return eigensolver_used_; }

  // What local_space_of() and weights() need, for storing a learned manifold in a model file.
  // The matrices may be views of a model file's bytes (SharedMatrix::view): a restored
  // manifold uses them in place.
  struct State {
    SharedMatrix<RowMatrix> S;           // N by m parameters
    SharedMatrix<IndexMatrix> neighbors; // N by k
    Centering centering = Centering::Sample;
    SharedMatrix<RowMatrix> G;           // k by (m N), row-major as stored: block i = T_i^+ P_i^{-1}
    std::vector<double> P_condition;     // N
    Eigen::VectorXd eigenvalues;         // lambda_2..lambda_{m+1}
  };
  State state() const;
  // A manifold restored from a State: weights() and local_space_of() work; samples(),
  // reconstruct() and project(), which need the descriptors, throw InvalidInputError.
  // InvalidInputError when the State's shapes disagree.
  static ShapeManifold from_state(State state);

  // The local space Algorithm 6.2 uses for s: the sample with the nearest parameter.
  int local_space_of(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // Weights w with f(s) = sum_j w_j x_{N_i(j)} (from x = x_i + X_i T_i^+ P_i^{-1} (s - s_i)).
  LocalWeights weights(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // The same weights in a given local space i (the synthesis picks i by body sizes).
  LocalWeights weights_in(int i, const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // x = f(s) = x_i + F_i (s - s_i), F_i = X_i T_i^+ (S_i T_i^+)^{-1} (Algorithm 6.2). Exact at
  // the samples for Centering::Sample. SolverError when P_i = S_i T_i^+ is singular.
  Eigen::VectorXd reconstruct(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  // The parameter of a new descriptor x: nearest sample i in R^n, local coordinate
  // tau = Q_i^T (x - x_i), s = s_i + P_i tau (the inverse of eq. 6.18).
  Eigen::VectorXd project(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  // Condition number (2-norm) of P_i = S_i T_i^+; above kMaxLocalCondition a local space
  // cannot be inverted.
  double local_condition(int i) const { return P_condition_[static_cast<std::size_t>(i)]; }
  static constexpr double kMaxLocalCondition = 1e12;

 private:
  void check_parameter(const Eigen::Ref<const Eigen::VectorXd>& s) const;
  void check_invertible(int i) const;
  Eigen::VectorXd reference_parameter(int i) const;  // S_N^T r
  Eigen::VectorXd reference_sample(int i) const;     // X_N^T r

  RowMatrix X_;
  SharedMatrix<RowMatrix> S_;
  SharedMatrix<IndexMatrix> neighbors_;
  Centering centering_ = Centering::Sample;
  Eigen::VectorXd r_;
  Eigen::MatrixXd T_pinv_;  // k by (m N): block i = T_i^+
  Eigen::MatrixXd P_;       // m by (m N): block i = P_i
  // k by (m N): block i = T_i^+ P_i^{-1}; row-major, the layout of a model file, so that a
  // restored manifold uses the file's values in place.
  SharedMatrix<RowMatrix> G_;
  Eigen::MatrixXd F_;       // n by (m N): block i = F_i (empty unless precomputed)
  std::vector<double> P_condition_;
  DimensionEstimate estimate_;
  Eigen::VectorXd eigenvalues_;
  Eigensolver eigensolver_used_ = Eigensolver::ShiftInvert;
  PointIndex parameter_index_;
};

// Connected components of the symmetrized k-nearest-neighbour graph.
int neighbor_graph_components(const IndexMatrix& neighbors);

}  // namespace mnk::manifold
