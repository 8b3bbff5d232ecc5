#include "linalg/sparse_cholesky.h"

#include <type_traits>
#include <string>

#include "core/error.h"

#if defined(MANIKIN_WITH_CHOLMOD)
#include "linalg/cholmod_glue.h"
#else
#include <Eigen/SparseCholesky>
#endif

namespace mnk::linalg {

#if defined(MANIKIN_WITH_CHOLMOD)

struct SparseCholesky::Impl {
  cholmod_glue::Common quiet;  // first: finished after the factor is freed
  cholmod_common& common = quiet.c;
  cholmod_factor* factor = nullptr;
  Eigen::Index n = 0;
  bool numeric = false;

  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
  }
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}

void SparseCholesky::analyze(const SparseMatrix& A) {
  if (A.rows() != A.cols()) throw InvalidInputError("Cholesky needs a square matrix");
  if (!A.isCompressed()) throw InternalError("Cholesky input must be compressed");
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  impl_->factor = cholmod_glue::analyze(A, impl_->common);
  impl_->n = A.rows();
  impl_->numeric = false;
}

void SparseCholesky::factorize(const SparseMatrix& A) {
  if (!impl_->factor) throw InternalError("factorize() before analyze()");
  if (A.rows() != impl_->n) throw InvalidInputError("matrix size differs from the analysed one");
  cholmod_sparse s = cholmod_glue::upper_view(A);
  cholmod_factorize(&s, impl_->factor, &impl_->common);
  impl_->numeric = false;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF)
    throw SolverError("matrix is not positive definite (CHOLMOD stopped at column " +
                      std::to_string(impl_->factor->minor) + " of " + std::to_string(impl_->n) + ")");
  cholmod_glue::throw_if_out_of_memory(impl_->common.status);
  if (impl_->common.status < CHOLMOD_OK)
    throw SolverError("CHOLMOD factorization failed (status " + std::to_string(impl_->common.status) + ")");
  impl_->numeric = true;
}

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
  SolveWorkspace once;
  solve_in_place(B, once);
}

LdltRowSolver SparseCholesky::row_solver() const {
  if (!impl_->numeric) throw InternalError("row_solver() before a successful factorize()");
  // A simplicial, packed LDL' copy, whatever form CHOLMOD chose for the factorization itself.
  cholmod_factor* f = cholmod_copy_factor(impl_->factor, &impl_->common);
  if (!f || !cholmod_change_factor(CHOLMOD_REAL, /*to_ll=*/0, /*to_super=*/0, /*to_packed=*/1,
                                   /*to_monotonic=*/1, f, &impl_->common)) {
    const int status = impl_->common.status;
    if (f) cholmod_free_factor(&f, &impl_->common);
    cholmod_glue::throw_if_out_of_memory(status);
    throw SolverError("CHOLMOD could not convert the factor to LDL' form");
  }
  LdltRowSolver r;
  r.n_ = impl_->n;
  const int* p = static_cast<const int*>(f->p);
  const int* i = static_cast<const int*>(f->i);
  const double* x = static_cast<const double*>(f->x);
  const int* perm = static_cast<const int*>(f->Perm);
  r.perm_.assign(perm, perm + r.n_);
  r.d_.resize(r.n_);
  r.colptr_.assign(1, 0);
  for (Eigen::Index j = 0; j < r.n_; ++j) {
    // Column j: the diagonal D(j) first, then the strictly lower entries of L.
    r.d_[j] = x[p[j]];
    for (int q = p[j] + 1; q < p[j + 1]; ++q) {
      r.rowind_.push_back(i[q]);
      r.values_.push_back(x[q]);
    }
    r.colptr_.push_back(static_cast<int>(r.rowind_.size()));
  }
  cholmod_free_factor(&f, &impl_->common);
  r.build_rows();
  return r;
}

struct SolveWorkspace::Impl {
  cholmod_glue::Common quiet;
  cholmod_glue::SolveBuffers buffers;
  ~Impl() { buffers.release(quiet.c); }
};

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B, SolveWorkspace& workspace) const {
  if (!impl_->numeric) throw InternalError("solve() before a successful factorize()");
  if (B.rows() != impl_->n) throw InvalidInputError("right-hand side has the wrong number of rows");
  SolveWorkspace::Impl& w = *workspace.impl_;
  cholmod_glue::solve_in_place(impl_->factor, B, w.buffers, w.quiet.c);
}

Eigen::Index SparseCholesky::rows() const { return impl_->n; }
bool SparseCholesky::factorized() const { return impl_->numeric; }
const char* SparseCholesky::backend_name() { return "CHOLMOD"; }
double SparseCholesky::analyzed_factor_nonzeros() const { return impl_->factor ? impl_->common.lnz : -1.0; }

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

LdltRowSolver SparseCholesky::row_solver() const {
  if (!impl_->numeric) throw InternalError("row_solver() before a successful factorize()");
  // Eigen: P A P^T = L D L^T with matrixL() unit lower and P = permutationP().
  LdltRowSolver r;
  r.n_ = impl_->n;
  const auto& P = impl_->ldlt.permutationP();
  r.perm_.resize(static_cast<std::size_t>(r.n_));
  for (Eigen::Index k = 0; k < r.n_; ++k) r.perm_[static_cast<std::size_t>(P.indices()[k])] = static_cast<int>(k);
  r.d_ = impl_->ldlt.vectorD();
  const SparseMatrix L = impl_->ldlt.matrixL();
  r.colptr_.assign(1, 0);
  for (Eigen::Index j = 0; j < L.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(L, j); it; ++it)
      if (it.row() > j) {
        r.rowind_.push_back(static_cast<int>(it.row()));
        r.values_.push_back(it.value());
      }
    r.colptr_.push_back(static_cast<int>(r.rowind_.size()));
  }
  r.build_rows();
  return r;
}

// Eigen's solve is const and keeps no scratch state, so it is already thread-safe.
void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B, SolveWorkspace&) const {
  solve_in_place(B);
}

Eigen::Index SparseCholesky::rows() const { return impl_->n; }
bool SparseCholesky::factorized() const { return impl_->numeric; }
const char* SparseCholesky::backend_name() { return "EIGEN"; }
double SparseCholesky::analyzed_factor_nonzeros() const { return -1.0; }

#endif

namespace {

constexpr int kPrefetchEntries = 24;

// y_j -= sum_q v_q y_{idx_q} over the entries of row/column j, for rows of K values of type S.
// The first sweep may read its right-hand side from `src` (src == y: in place).
template <int K, class S>
void gather_sweep(Eigen::Index n, Eigen::Index kk, const std::vector<int>& ptr, const std::vector<int>& idx,
                  const std::vector<S>& val, S* y, bool forward, const S* src) {
  const Eigen::Index k = K > 0 ? K : kk;
  for (Eigen::Index step = 0; step < n; ++step) {
    const Eigen::Index j = forward ? step : n - 1 - step;
    S* yj = y + j * k;
    const S* sj = src + j * k;
    const int q0 = ptr[static_cast<std::size_t>(j)], q1 = ptr[static_cast<std::size_t>(j) + 1];
    if constexpr (K > 0) {
      // Fixed-size Eigen rows: the row update is SIMD across the K values (left to itself the
      // compiler may vectorize across q instead, with gathers, which is several times slower).
      using Row = Eigen::Array<S, K, 1>;
      Row acc = Eigen::Map<const Row>(sj);
      // The gathered rows are scattered over y: fetch the ones a few entries ahead.
      const int ahead = forward ? q0 + kPrefetchEntries : q1 + kPrefetchEntries;
      if (ahead < static_cast<int>(idx.size())) __builtin_prefetch(y + static_cast<Eigen::Index>(idx[static_cast<std::size_t>(ahead)]) * K);
      for (int q = q0; q < q1; ++q)
        acc -= val[static_cast<std::size_t>(q)] *
               Eigen::Map<const Row>(y + static_cast<Eigen::Index>(idx[static_cast<std::size_t>(q)]) * K);
      Eigen::Map<Row> out(yj);
      out = acc;
    } else {
      if (sj != yj)
        for (Eigen::Index c = 0; c < k; ++c) yj[c] = sj[c];
      for (int q = q0; q < q1; ++q) {
        const S* yi = y + static_cast<Eigen::Index>(idx[static_cast<std::size_t>(q)]) * k;
        const S v = val[static_cast<std::size_t>(q)];
        for (Eigen::Index c = 0; c < k; ++c) yj[c] -= v * yi[c];
      }
    }
  }
}

// Forward (L, by row), diagonal and backward (L^T, by column) substitution.
template <int K>
void ldlt_row_sweep(Eigen::Index n, Eigen::Index k, const std::vector<int>& rowptr, const std::vector<int>& colind,
                    const std::vector<double>& rvalues, const std::vector<int>& colptr,
                    const std::vector<int>& rowind, const std::vector<double>& values, const Eigen::VectorXd& d,
                    double* y, const double* src) {
  gather_sweep<K, double>(n, k, rowptr, colind, rvalues, y, true, src);
  for (Eigen::Index j = 0; j < n; ++j) {
    const double inv = 1.0 / d[j];
    for (Eigen::Index c = 0; c < k; ++c) y[j * k + c] *= inv;
  }
  gather_sweep<K, double>(n, k, colptr, rowind, values, y, false, y);
}

}  // namespace

void LdltRowSolver::build_rows() {
  rowptr_.assign(static_cast<std::size_t>(n_) + 1, 0);
  for (int i : rowind_) ++rowptr_[static_cast<std::size_t>(i) + 1];
  for (Eigen::Index i = 0; i < n_; ++i) rowptr_[static_cast<std::size_t>(i) + 1] += rowptr_[static_cast<std::size_t>(i)];
  colind_.resize(rowind_.size());
  rvalues_.resize(values_.size());
  std::vector<int> next(rowptr_.begin(), rowptr_.end() - 1);
  for (Eigen::Index j = 0; j < n_; ++j)
    for (int q = colptr_[static_cast<std::size_t>(j)]; q < colptr_[static_cast<std::size_t>(j) + 1]; ++q) {
      const int at = next[static_cast<std::size_t>(rowind_[static_cast<std::size_t>(q)])]++;
      colind_[static_cast<std::size_t>(at)] = static_cast<int>(j);
      rvalues_[static_cast<std::size_t>(at)] = values_[static_cast<std::size_t>(q)];
    }
  values_single_.assign(values_.begin(), values_.end());
  rvalues_single_.assign(rvalues_.begin(), rvalues_.end());
  dinv_single_.resize(static_cast<std::size_t>(n_));
  for (Eigen::Index j = 0; j < n_; ++j) dinv_single_[static_cast<std::size_t>(j)] = static_cast<float>(1.0 / d_[j]);
}

double LdltRowSolver::solve_permuted_single_in_place(SingleRows& B) const {
  if (B.rows != n_) throw InvalidInputError("right-hand side has the wrong number of rows");
  const Eigen::Index kp = B.stride();
  float* y = B.values.data();
  double quadratic = 0;
  auto run = [&](auto K) {
    constexpr int kK = decltype(K)::value;
    gather_sweep<kK, float>(n_, kp, rowptr_, colind_, rvalues_single_, y, true, y);
    for (Eigen::Index j = 0; j < n_; ++j) {
      const float inv = dinv_single_[static_cast<std::size_t>(j)];
      float sq = 0;
      for (Eigen::Index c = 0; c < kp; ++c) {
        sq += y[j * kp + c] * y[j * kp + c];
        y[j * kp + c] *= inv;
      }
      quadratic += static_cast<double>(sq) * static_cast<double>(inv);
    }
    gather_sweep<kK, float>(n_, kp, colptr_, rowind_, values_single_, y, false, y);
  };
  if (kp == 12) run(std::integral_constant<int, 12>{});
  else if (kp == 4) run(std::integral_constant<int, 4>{});
  else run(std::integral_constant<int, 0>{});
  return quadratic;
}

void LdltRowSolver::solve_permuted_single(const RowMatrixXd& B, RowMatrixXd& X, SingleRows& y) const {
  if (B.rows() != n_) throw InvalidInputError("right-hand side has the wrong number of rows");
  const Eigen::Index k = B.cols();
  y.resize(n_, k);
  for (Eigen::Index j = 0; j < n_; ++j)
    for (Eigen::Index c = 0; c < k; ++c) y.row(j)[c] = static_cast<float>(B(j, c));
  solve_permuted_single_in_place(y);
  X.resize(n_, k);
  for (Eigen::Index j = 0; j < n_; ++j)
    for (Eigen::Index c = 0; c < k; ++c) X(j, c) = y.row(j)[c];
}

void LdltRowSolver::solve(const RowMatrixXd& B, RowMatrixXd& X, RowMatrixXd& Y) const {
  if (B.rows() != n_) throw InvalidInputError("right-hand side has the wrong number of rows");
  const Eigen::Index k = B.cols();
  Y.resize(n_, k);
  X.resize(n_, k);
  for (Eigen::Index j = 0; j < n_; ++j) Y.row(j) = B.row(perm_[static_cast<std::size_t>(j)]);
  sweep(Y.data(), Y.data(), k);
  for (Eigen::Index j = 0; j < n_; ++j) X.row(perm_[static_cast<std::size_t>(j)]) = Y.row(j);
}

void LdltRowSolver::solve_permuted_in_place(Eigen::Ref<RowMatrixXd> B) const {
  if (B.rows() != n_) throw InvalidInputError("right-hand side has the wrong number of rows");
  if (B.outerStride() != B.cols()) throw InternalError("row solve needs contiguous rows");
  sweep(B.data(), B.data(), B.cols());
}

void LdltRowSolver::solve_permuted(const RowMatrixXd& B, RowMatrixXd& X) const {
  if (B.rows() != n_) throw InvalidInputError("right-hand side has the wrong number of rows");
  X.resize(n_, B.cols());
  sweep(X.data(), B.data(), B.cols());
}

void LdltRowSolver::sweep(double* y, const double* src, Eigen::Index k) const {
  switch (k) {
    case 3: ldlt_row_sweep<3>(n_, k, rowptr_, colind_, rvalues_, colptr_, rowind_, values_, d_, y, src); break;
    case 9: ldlt_row_sweep<9>(n_, k, rowptr_, colind_, rvalues_, colptr_, rowind_, values_, d_, y, src); break;
    default: ldlt_row_sweep<0>(n_, k, rowptr_, colind_, rvalues_, colptr_, rowind_, values_, d_, y, src); break;
  }
}

void LdltRowSolver::solve_in_place(Eigen::Ref<RowMatrixXd> B) const {
  RowMatrixXd in = B, out, scratch;
  solve(in, out, scratch);
  B = out;
}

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
