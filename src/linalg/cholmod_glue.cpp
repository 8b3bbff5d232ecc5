#include "linalg/cholmod_glue.h"

#if defined(MANIKIN_WITH_CHOLMOD)

#include <new>
#include <string>

#include "core/error.h"

namespace mnk::linalg::cholmod_glue {

Common::Common() {
  cholmod_start(&c);
  c.print = 0;
  c.error_handler = nullptr;
}

Common::~Common() { cholmod_finish(&c); }

void SolveBuffers::release(cholmod_common& common) {
  if (x) cholmod_free_dense(&x, &common);
  if (y) cholmod_free_dense(&y, &common);
  if (e) cholmod_free_dense(&e, &common);
}

cholmod_sparse upper_view(const SparseMatrix& A) {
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

void throw_if_out_of_memory(int status) {
  if (status == CHOLMOD_OUT_OF_MEMORY || status == CHOLMOD_TOO_LARGE) throw std::bad_alloc();
}

cholmod_factor* analyze(const SparseMatrix& A, cholmod_common& common) {
  cholmod_sparse s = upper_view(A);
  cholmod_factor* factor = cholmod_analyze(&s, &common);
  if (!factor || common.status < CHOLMOD_OK) {
    const int status = common.status;
    if (factor) cholmod_free_factor(&factor, &common);
    throw_if_out_of_memory(status);
    throw SolverError("CHOLMOD analysis failed (status " + std::to_string(status) + ")");
  }
  return factor;
}

void solve_in_place(cholmod_factor* L, Eigen::Ref<Eigen::MatrixXd> B, SolveBuffers& buffers, cholmod_common& common) {
  if (B.cols() == 0) return;
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(B.rows());
  b.ncol = static_cast<size_t>(B.cols());
  b.nzmax = b.nrow * b.ncol;
  b.d = static_cast<size_t>(B.outerStride());
  b.x = B.data();
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, L, &b, nullptr, &buffers.x, nullptr, &buffers.y, &buffers.e, &common)) {
    throw_if_out_of_memory(common.status);
    throw SolverError("CHOLMOD solve failed (status " + std::to_string(common.status) + ")");
  }
  const double* xv = static_cast<const double*>(buffers.x->x);
  const auto ld = static_cast<Eigen::Index>(buffers.x->d);
  for (Eigen::Index c = 0; c < B.cols(); ++c) B.col(c) = Eigen::Map<const Eigen::VectorXd>(xv + c * ld, B.rows());
}

}  // namespace mnk::linalg::cholmod_glue

#endif
