#include "linalg/sparse_ldlt.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

#if defined(MANIKIN_WITH_CHOLMOD)
#include "linalg/cholmod_glue.h"
#else
#include <Eigen/SparseCholesky>
#endif

namespace mnk::linalg {

namespace {

// Pivot statistics shared by both backends: D is the diagonal of the LDL' factor.
struct PivotStats {
  Eigen::Index negative = 0;
  double ratio = 0.0;
  bool finite_nonzero = true;
};

template <class Get>
PivotStats pivot_stats(Eigen::Index n, Get d) {
  PivotStats s;
  double lo = INFINITY, hi = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double v = d(j);
    if (!std::isfinite(v) || v == 0.0) s.finite_nonzero = false;
    if (v < 0) ++s.negative;
    lo = std::min(lo, std::abs(v));
    hi = std::max(hi, std::abs(v));
  }
  s.ratio = hi > 0 ? lo / hi : 0.0;
  return s;
}

}  // namespace

#if defined(MANIKIN_WITH_CHOLMOD)

struct SparseLdlt::Impl {
  cholmod_glue::Common quiet;  // first: finished after the factor is freed
  cholmod_common& common = quiet.c;
  cholmod_factor* factor = nullptr;
  // Reused solve workspaces (cholmod_solve2), so the solves of an eigensolver do not allocate.
  cholmod_glue::SolveBuffers buffers;
  Eigen::Index n = 0;
  bool numeric = false;
  PivotStats pivots;

  Impl() {
    common.supernodal = CHOLMOD_SIMPLICIAL;  // LDL' without pivoting: simplicial only
    common.final_ll = 0;
  }
  ~Impl() {
    buffers.release(common);
    if (factor) cholmod_free_factor(&factor, &common);
  }
};

SparseLdlt::SparseLdlt() : impl_(std::make_unique<Impl>()) {}

void SparseLdlt::analyze(const SparseMatrix& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("LDL' needs a square matrix");
  if (!A.isCompressed()) throw InternalError("LDL' input must be compressed");
  impl_->buffers.release(impl_->common);
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  impl_->factor = cholmod_glue::analyze(A, impl_->common);
  impl_->n = A.rows();
  impl_->numeric = false;
}

void SparseLdlt::factorize(const SparseMatrix& A) {
  if (!impl_->factor) throw InternalError("factorize() before analyze()");
  if (A.rows() != impl_->n || A.cols() != impl_->n)
    throw InvalidInputError("matrix size differs from the analysed one");
  cholmod_sparse s = cholmod_glue::upper_view(A);
  impl_->numeric = false;
  cholmod_factorize(&s, impl_->factor, &impl_->common);
  if (impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD LDL' factorization failed (status " + std::to_string(impl_->common.status) + ")");
  cholmod_factor* L = impl_->factor;
  if (L->is_super || L->is_ll) throw InternalError("CHOLMOD did not return a simplicial LDL' factor");
  const int* Lp = static_cast<const int*>(L->p);
  const double* Lx = static_cast<const double*>(L->x);
  impl_->pivots = pivot_stats(impl_->n, [&](Eigen::Index j) { return Lx[Lp[j]]; });
  if (impl_->common.status == CHOLMOD_NOT_POSDEF || !impl_->pivots.finite_nonzero)
    throw SolverError("LDL' factorization met a zero or non-finite pivot: the matrix is singular "
                      "(a shift on an eigenvalue?)");
  impl_->numeric = true;
}

void SparseLdlt::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  cholmod_glue::solve_in_place(impl_->factor, B, impl_->buffers, impl_->common);
}

Eigen::Index SparseLdlt::rows() const { return impl_->n; }
bool SparseLdlt::analyzed() const { return impl_->factor != nullptr; }
const char* SparseLdlt::backend_name() { return "CHOLMOD"; }

#else  // Eigen backend

struct SparseLdlt::Impl {
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper> ldlt;
  Eigen::Index n = 0;
  bool symbolic = false;
  bool numeric = false;
  PivotStats pivots;
};

SparseLdlt::SparseLdlt() : impl_(std::make_unique<Impl>()) {}

void SparseLdlt::analyze(const SparseMatrix& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("LDL' needs a square matrix");
  impl_->ldlt.analyzePattern(A);
  impl_->n = A.rows();
  impl_->symbolic = true;
  impl_->numeric = false;
}

void SparseLdlt::factorize(const SparseMatrix& A) {
  if (!impl_->symbolic) throw InternalError("factorize() before analyze()");
  if (A.rows() != impl_->n || A.cols() != impl_->n)
    throw InvalidInputError("matrix size differs from the analysed one");
  impl_->numeric = false;
  impl_->ldlt.factorize(A);
  // Eigen stops (NumericalIssue) at an exactly zero pivot; the statistics catch the rest.
  if (impl_->ldlt.info() != Eigen::Success)
    throw SolverError("LDL' factorization met a zero pivot: the matrix is singular (a shift on an eigenvalue?)");
  const auto& d = impl_->ldlt.vectorD();
  impl_->pivots = pivot_stats(impl_->n, [&](Eigen::Index j) { return d[j]; });
  if (!impl_->pivots.finite_nonzero)
    throw SolverError("LDL' factorization met a zero or non-finite pivot: the matrix is singular");
  impl_->numeric = true;
}

void SparseLdlt::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  for (Eigen::Index c = 0; c < B.cols(); ++c) B.col(c) = impl_->ldlt.solve(Eigen::VectorXd(B.col(c)));
}

Eigen::Index SparseLdlt::rows() const { return impl_->n; }
bool SparseLdlt::analyzed() const { return impl_->symbolic; }
const char* SparseLdlt::backend_name() { return "EIGEN"; }

#endif

SparseLdlt::~SparseLdlt() = default;
SparseLdlt::SparseLdlt(SparseLdlt&&) noexcept = default;
SparseLdlt& SparseLdlt::operator=(SparseLdlt&&) noexcept = default;

bool SparseLdlt::factorized() const { return impl_->numeric; }

Eigen::Index SparseLdlt::negative_pivots() const {
  if (!impl_->numeric) throw InternalError("negative_pivots() before a successful factorize()");
  return impl_->pivots.negative;
}

double SparseLdlt::pivot_ratio() const {
  if (!impl_->numeric) throw InternalError("pivot_ratio() before a successful factorize()");
  return impl_->pivots.ratio;
}

Eigen::MatrixXd SparseLdlt::solve(const Eigen::MatrixXd& B) const {
  Eigen::MatrixXd X = B;
  solve_in_place(X);
  return X;
}

}  // namespace mnk::linalg
