#include "manifold/shape_manifold.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <numeric>
#include <string>

#include "core/error.h"
#include "manifold/alignment.h"
#include "manifold/knn.h"

namespace mnk::manifold {

namespace {

void check_options(Eigen::Index N, Eigen::Index n, const ManifoldOptions& o) {
  if (N < 4 || n < 1)
    throw InvalidInputError("a manifold needs at least 4 samples of dimension >= 1, got " + std::to_string(N) +
                            " by " + std::to_string(n));
  if (o.k < 3 || o.k >= N)
    throw InvalidInputError("k = " + std::to_string(o.k) + " neighbours (the sample included) must lie in [3, N - 1 = " +
                            std::to_string(N - 1) + "]");
  if (o.m < 0 || (o.m > 0 && o.m > o.k - 2))
    throw InvalidInputError("m = " + std::to_string(o.m) + " must lie in [1, k - 2 = " + std::to_string(o.k - 2) +
                            "] (0 = estimate): a local space of k samples has k - 1 directions and needs one spare");
  if (o.eigensolver != Eigensolver::Auto && o.eigensolver != Eigensolver::ShiftInvert && o.eigensolver != Eigensolver::Lanczos &&
      o.eigensolver != Eigensolver::Dense)
    throw InvalidInputError("unknown eigensolver " + std::to_string(static_cast<int>(o.eigensolver)));
  if (o.centering != Centering::Sample && o.centering != Centering::Mean)
    throw InvalidInputError("unknown centering " + std::to_string(static_cast<int>(o.centering)));
}

// Block i (columns i*c .. i*c + c - 1) of a matrix of per-sample blocks.
template <class M>
auto block(M& A, int i, Eigen::Index c) {
  return A.middleCols(static_cast<Eigen::Index>(i) * c, c);
}

RowMatrix gather_rows(const Eigen::Ref<const RowMatrix>& A, const Eigen::Ref<const IndexMatrix>& neighbors, int i) {
  const Eigen::Index k = neighbors.cols();
  RowMatrix out(k, A.cols());
  for (Eigen::Index j = 0; j < k; ++j) out.row(j) = A.row(neighbors(i, j));
  return out;
}

}  // namespace

int neighbor_graph_components(const IndexMatrix& neighbors) {
  const int N = static_cast<int>(neighbors.rows());
  std::vector<int> parent(static_cast<std::size_t>(N));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a) a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    return a;
  };
  int components = N;
  for (int i = 0; i < N; ++i)
    for (Eigen::Index j = 1; j < neighbors.cols(); ++j) {
      const int a = find(i), b = find(neighbors(i, j));
      if (a != b) {
        parent[static_cast<std::size_t>(a)] = b;
        --components;
      }
    }
  return components;
}

ShapeManifold ShapeManifold::learn(const Eigen::Ref<const RowMatrix>& X, const ManifoldOptions& o) {
  const Eigen::Index N = X.rows(), n = X.cols();
  check_options(N, n, o);
  require_finite(X, "sample");
  ShapeManifold sm;
  sm.X_ = X;
  sm.centering_ = o.centering;
  const IndexMatrix neighbors = knn_exact(sm.X_, o.k);
  sm.neighbors_ = neighbors;
  const int components = neighbor_graph_components(neighbors);
  if (components > 1)
    throw SolverError("the " + std::to_string(o.k) + "-nearest-neighbour graph falls apart into " +
                      std::to_string(components) + " components, so their parameters cannot be aligned; raise k");
  const int k = o.k;
  sm.r_ = reference_weights(o.centering, k);

  std::vector<LocalEigen> eigs(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i)
    eigs[static_cast<std::size_t>(i)] = local_gram_eigen(gather_rows(sm.X_, sm.neighbors_, i), sm.r_, i);
  sm.estimate_ = estimate_dimension(eigs, o.explained_variance);
  const int m = o.m > 0 ? o.m : sm.estimate_.estimate;
  if (m > k - 2)
    throw InvalidInputError("the estimated dimension " + std::to_string(m) + " needs k >= " + std::to_string(m + 2) +
                            " neighbours (k = " + std::to_string(k) + "); raise k or set m");

  std::vector<LocalSpace> spaces(static_cast<std::size_t>(N));
  for (int i = 0; i < N; ++i) spaces[static_cast<std::size_t>(i)] = local_space(eigs[static_cast<std::size_t>(i)], m, i);
  eigs.clear();

  // Algorithm 6.1: A = L M, parameters from the eigenvectors 2..m+1 of A A^T.
  const linalg::SparseMatrix A = alignment_L(neighbors, sm.r_) * alignment_M(spaces);
  const linalg::SparseMatrix K = A * linalg::SparseMatrix(A.transpose());
  const AlignmentSpectrum spec = alignment_spectrum(K, m, o.eigensolver);
  sm.eigenvalues_ = spec.values;
  sm.eigensolver_used_ = spec.used;
  RowMatrix S = spec.vectors * std::sqrt(static_cast<double>(N));
  for (int c = 0; c < m; ++c) {
    Eigen::Index at = 0;
    S.col(c).cwiseAbs().maxCoeff(&at);
    if (S(at, c) < 0) S.col(c) *= -1.0;
  }
  sm.S_ = std::move(S);

  // Per local space: P_i = S_i T_i^+, G_i = T_i^+ P_i^{-1}, F_i = X_i G_i.
  sm.T_pinv_.resize(k, m * N);
  sm.P_.resize(m, m * N);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(k, m * N);
  if (o.precompute_F) sm.F_.setZero(n, m * N);
  sm.P_condition_.assign(static_cast<std::size_t>(N), 0.0);
  const Eigen::RowVectorXd ones = Eigen::RowVectorXd::Ones(k);
  for (int i = 0; i < N; ++i) {
    const LocalSpace& ls = spaces[static_cast<std::size_t>(i)];
    const Eigen::MatrixXd SN = gather_rows(sm.S_, sm.neighbors_, i).transpose();  // m by k
    const Eigen::MatrixXd Si = SN - (SN * sm.r_) * ones;
    const Eigen::MatrixXd Pi = Si * ls.T_pinv;
    block(sm.T_pinv_, i, m) = ls.T_pinv;
    block(sm.P_, i, m) = Pi;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Pi);
    const double smin = svd.singularValues()[m - 1];
    const double cond = smin > 0 ? svd.singularValues()[0] / smin : INFINITY;
    sm.P_condition_[static_cast<std::size_t>(i)] = cond;
    if (!(cond <= kMaxLocalCondition)) continue;
    const Eigen::MatrixXd Gi = ls.T_pinv * Pi.inverse();
    block(G, i, m) = Gi;
    if (o.precompute_F) {
      const Eigen::MatrixXd XN = gather_rows(sm.X_, sm.neighbors_, i).transpose();  // n by k
      block(sm.F_, i, m) = XN * Gi - (XN * sm.r_) * (ones * Gi);
    }
  }
  sm.G_ = RowMatrix(G);
  sm.parameter_index_ = PointIndex(sm.S_);
  return sm;
}

void ShapeManifold::check_parameter(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  if (s.size() != S_.cols())
    throw InvalidInputError("parameter has " + std::to_string(s.size()) + " components, the manifold has m = " +
                            std::to_string(S_.cols()));
  for (Eigen::Index j = 0; j < s.size(); ++j)
    if (!std::isfinite(s[j])) throw InvalidInputError("parameter component " + std::to_string(j) + " is not finite");
}

void ShapeManifold::check_invertible(int i) const {
  const double c = P_condition_[static_cast<std::size_t>(i)];
  if (!(c <= kMaxLocalCondition))
    throw SolverError("local space " + std::to_string(i) + " maps its local coordinates to parameters by a singular P_i (condition " +
                      std::to_string(c) + " > " + std::to_string(kMaxLocalCondition) + "), so no shape can be reconstructed there");
}

Eigen::VectorXd ShapeManifold::reference_parameter(int i) const {
  return gather_rows(S_, neighbors_, i).transpose() * r_;
}

Eigen::VectorXd ShapeManifold::reference_sample(int i) const {
  return gather_rows(X_, neighbors_, i).transpose() * r_;
}

int ShapeManifold::local_space_of(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check_parameter(s);
  return parameter_index_.nearest(s.data());
}

LocalWeights ShapeManifold::weights(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  return weights_in(local_space_of(s), s);
}

LocalWeights ShapeManifold::weights_in(int i, const Eigen::Ref<const Eigen::VectorXd>& s) const {
  check_parameter(s);
  if (i < 0 || i >= S_.rows())
    throw InvalidInputError("local space " + std::to_string(i) + " outside [0, " + std::to_string(S_.rows()) + ")");
  check_invertible(i);
  const Eigen::Index m = S_.cols(), k = neighbors_.cols();
  // The block copied to a column-major k x m matrix first: the product then sums in the order
  // it always did (G_ was column-major before it was held row-major), so weights stay bit
  // for bit what they were.
  const Eigen::MatrixXd Gi = block(G_, i, m);
  const Eigen::VectorXd g = Gi * (s - reference_parameter(i));
  LocalWeights w;
  w.local_space = i;
  w.indices.assign(neighbors_.row(i).data(), neighbors_.row(i).data() + k);
  // x = x_ref + X_i g with X_i = X_N (I - r e^T): weights r + g - r (e^T g).
  w.weights = r_ + g - r_ * g.sum();
  return w;
}

ShapeManifold::State ShapeManifold::state() const {
  return State{S_, neighbors_, centering_, G_, P_condition_, eigenvalues_};
}

ShapeManifold ShapeManifold::from_state(State st) {
  const Eigen::Index n = st.S.rows(), m = st.S.cols(), k = st.neighbors.cols();
  if (n < 2 || m < 1 || st.neighbors.rows() != n || k < 2 || st.G.rows() != k || st.G.cols() != m * n ||
      static_cast<Eigen::Index>(st.P_condition.size()) != n || st.eigenvalues.size() != m)
    throw InvalidInputError("manifold state has inconsistent shapes");
  if ((st.neighbors.array() < 0).any() || (st.neighbors.array() >= n).any())
    throw InvalidInputError("manifold state has a neighbour index out of range");
  for (Eigen::Index i = 0; i < n; ++i)
    if (st.neighbors(i, 0) != i) throw InvalidInputError("manifold state: local space " + std::to_string(i) + " does not start with its sample");
  if (!st.S.allFinite() || !st.G.allFinite()) throw InvalidInputError("manifold state has non-finite values");
  ShapeManifold sm;
  sm.S_ = std::move(st.S);  // shared, not copied: in place in a model file's bytes when loaded
  sm.neighbors_ = std::move(st.neighbors);
  sm.centering_ = st.centering;
  sm.r_ = reference_weights(st.centering, static_cast<int>(k));
  sm.G_ = std::move(st.G);
  sm.P_condition_ = std::move(st.P_condition);
  sm.eigenvalues_ = std::move(st.eigenvalues);
  sm.parameter_index_ = PointIndex(sm.S_);
  return sm;
}

Eigen::VectorXd ShapeManifold::reconstruct(const Eigen::Ref<const Eigen::VectorXd>& s) const {
  if (X_.rows() == 0) throw InvalidInputError("this manifold was restored without its descriptors: it gives weights, not descriptors");
  if (F_.size() == 0) {
    const LocalWeights w = weights(s);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(X_.cols());
    for (std::size_t j = 0; j < w.indices.size(); ++j) x += w.weights[static_cast<Eigen::Index>(j)] * X_.row(w.indices[j]).transpose();
    return x;
  }
  const int i = local_space_of(s);
  check_invertible(i);
  return reference_sample(i) + block(F_, i, S_.cols()) * (s - reference_parameter(i));
}

Eigen::VectorXd ShapeManifold::project(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (X_.rows() == 0) throw InvalidInputError("this manifold was restored without its descriptors: it gives weights, not descriptors");
  require_finite(RowMatrix(x.transpose()), "descriptor");
  const int i = nearest_sample(X_, x);
  const Eigen::Index m = S_.cols();
  const RowMatrix XN = gather_rows(X_, neighbors_, i);
  const Eigen::RowVectorXd ref = r_.transpose() * XN;
  const Eigen::VectorXd d = x - ref.transpose();
  const Eigen::VectorXd tau = block(T_pinv_, i, m).transpose() * ((XN.rowwise() - ref) * d);
  return reference_parameter(i) + block(P_, i, m) * tau;
}

}  // namespace mnk::manifold
