#include "linalg/sparse_cholesky.h"

#include <string>

#include "core/error.h"

#if defined(MANIKIN_WITH_CHOLMOD)
#include <cholmod.h>
#else
#include <Eigen/SparseCholesky>
#endif

namespace mnk::linalg {

#if defined(MANIKIN_WITH_CHOLMOD)

struct SparseCholesky::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  Eigen::Index n = 0;
  bool numeric = false;

  Impl() {
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  // A view of an Eigen CSC matrix; CHOLMOD reads only the upper triangle (stype = 1).
  static cholmod_sparse view(const SparseMatrix& A) {
    cholmod_sparse s{};
    s.nrow = static_cast<size_t>(A.rows());
    s.ncol = static_cast<size_t>(A.cols());
    s.nzmax = static_cast<size_t>(A.nonZeros());
    s.p = const_cast<int*>(A.outerIndexPtr());
    s.i = const_cast<int*>(A.innerIndexPtr());
    s.x = const_cast<double*>(A.valuePtr());
    s.stype = 1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.sorted = 1;
    s.packed = 1;
    return s;
  }
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}

void SparseCholesky::analyze(const SparseMatrix& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("Cholesky needs a square matrix");
  if (!A.isCompressed()) throw InternalError("Cholesky input must be compressed");
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  cholmod_sparse s = Impl::view(A);
  impl_->factor = cholmod_analyze(&s, &impl_->common);
  if (!impl_->factor || impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD analysis failed (status " + std::to_string(impl_->common.status) + ")");
  impl_->n = A.rows();
  impl_->numeric = false;
}

void SparseCholesky::factorize(const SparseMatrix& A) {
  if (!impl_->factor) throw InternalError("factorize() before analyze()");
  if (A.rows() != impl_->n) throw InvalidInputError("matrix size differs from the analysed one");
  cholmod_sparse s = Impl::view(A);
  cholmod_factorize(&s, impl_->factor, &impl_->common);
  impl_->numeric = false;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF)
    throw SolverError("matrix is not positive definite (CHOLMOD stopped at column " +
                      std::to_string(impl_->factor->minor) + " of " + std::to_string(impl_->n) + ")");
  if (impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD factorization failed (status " + std::to_string(impl_->common.status) + ")");
  impl_->numeric = true;
}

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  if (B.cols() == 0) return;
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = static_cast<size_t>(B.outerStride());
  b.x = B.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* x = cholmod_solve(CHOLMOD_A, impl_->factor, &b, &impl_->common);
  if (!x) throw SolverError("CHOLMOD solve failed (status " + std::to_string(impl_->common.status) + ")");
  const double* xv = static_cast<const double*>(x->x);
  for (Eigen::Index c = 0; c < B.cols(); ++c)
    for (Eigen::Index r = 0; r < B.rows(); ++r) B(r, c) = xv[c * static_cast<Eigen::Index>(x->d) + r];
  cholmod_free_dense(&x, &impl_->common);
}

struct SolveWorkspace::Impl {
  cholmod_common common;
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  Impl() {
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;
  }
  ~Impl() {
    cholmod_free_dense(&x, &common);
    cholmod_free_dense(&y, &common);
    cholmod_free_dense(&e, &common);
    cholmod_finish(&common);
  }
};

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B, SolveWorkspace& workspace) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  if (B.cols() == 0) return;
  SolveWorkspace::Impl& w = *workspace.impl_;
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = static_cast<size_t>(B.outerStride());
  b.x = B.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  // cholmod_solve2 reuses x, y and e when their sizes fit, so repeated solves do not allocate.
  if (!cholmod_solve2(CHOLMOD_A, impl_->factor, &b, nullptr, &w.x, nullptr, &w.y, &w.e, &w.common))
    throw SolverError("CHOLMOD solve failed (status " + std::to_string(w.common.status) + ")");
  const double* xv = static_cast<const double*>(w.x->x);
  const auto ld = static_cast<Eigen::Index>(w.x->d);
  for (Eigen::Index c = 0; c < B.cols(); ++c)
    for (Eigen::Index r = 0; r < B.rows(); ++r) B(r, c) = xv[c * ld + r];
}

Eigen::Index SparseCholesky::rows() const { return impl_->n; }
bool SparseCholesky::factorized() const { return impl_->numeric; }
const char* SparseCholesky::backend_name() { return "CHOLMOD"; }

#else  // Eigen backend

struct SparseCholesky::Impl {
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Upper> ldlt;
  Eigen::Index n = 0;
  bool numeric = false;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}

void SparseCholesky::analyze(const SparseMatrix& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("Cholesky needs a square matrix");
  impl_->ldlt.analyzePattern(A);
  impl_->n = A.rows();
  impl_->numeric = false;
}

void SparseCholesky::factorize(const SparseMatrix& A) {
  if (A.rows() != impl_->n) throw InvalidInputError("matrix size differs from the analysed one");
  impl_->ldlt.factorize(A);
  impl_->numeric = false;
  if (impl_->ldlt.info() != Eigen::Success)
    throw SolverError("sparse LDLT factorization failed: the matrix is singular");
  const auto& d = impl_->ldlt.vectorD();
  if ((d.array() <= 0).any()) throw SolverError("matrix is not positive definite (LDLT pivot <= 0)");
  impl_->numeric = true;
}

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  B = impl_->ldlt.solve(Eigen::MatrixXd(B));
}

struct SolveWorkspace::Impl {};

// Eigen's solve is const and keeps no scratch state, so it is already thread-safe.
void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B, SolveWorkspace&) const {
  solve_in_place(B);
}

Eigen::Index SparseCholesky::rows() const { return impl_->n; }
bool SparseCholesky::factorized() const { return impl_->numeric; }
const char* SparseCholesky::backend_name() { return "EIGEN"; }

#endif

SolveWorkspace::SolveWorkspace() : impl_(std::make_unique<Impl>()) {}
SolveWorkspace::~SolveWorkspace() = default;
SolveWorkspace::SolveWorkspace(SolveWorkspace&&) noexcept = default;
SolveWorkspace& SolveWorkspace::operator=(SolveWorkspace&&) noexcept = default;

SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  Eigen::MatrixXd X = B;
  solve_in_place(X);
  return X;
}

}  // namespace mnk::linalg
