// What the two CHOLMOD-backed solvers (sparse_cholesky.cpp, sparse_ldlt.cpp) share: a quiet
// cholmod_common, views of Eigen data as CHOLMOD structs without copying, the analysis, and a
// solve whose workspaces are reused. Only in CHOLMOD builds (MANIKIN_WITH_CHOLMOD).
#pragma once

#if defined(MANIKIN_WITH_CHOLMOD)

#include <cholmod.h>

#include <Eigen/Core>

#include "linalg/sparse_cholesky.h"  // SparseMatrix

namespace mnk::linalg::cholmod_glue {

// cholmod_start with printing and the error handler off (errors are read from status);
// cholmod_finish on destruction. Declare it before the factors it allocates.
struct Common {
  cholmod_common c;
  Common();
  ~Common();
  Common(const Common&) = delete;
  Common& operator=(const Common&) = delete;
};

// The solution workspaces of cholmod_solve2, kept between solves (no allocation once they fit).
struct SolveBuffers {
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  void release(cholmod_common& common);
};

// A view of an Eigen CSC matrix as a symmetric cholmod_sparse of which CHOLMOD reads only the
// upper triangle (stype = 1).
cholmod_sparse upper_view(const SparseMatrix& A);

// std::bad_alloc when a CHOLMOD status says it ran out of memory (CHOLMOD_OUT_OF_MEMORY or
// CHOLMOD_TOO_LARGE): a solver failure it is not, and callers that turn a SolverError into a
// statement about the matrix ("not positive definite", "free to move rigidly") must not see
// one (the C API reports std::bad_alloc as MNK_ENOMEM).
void throw_if_out_of_memory(int status);

// The symbolic analysis of square, compressed A; std::bad_alloc when memory runs out,
// SolverError "CHOLMOD analysis failed" otherwise.
cholmod_factor* analyze(const SparseMatrix& A, cholmod_common& common);

// B := A^{-1} B with the factor L of A, through `buffers`.
void solve_in_place(cholmod_factor* L, Eigen::Ref<Eigen::MatrixXd> B, SolveBuffers& buffers, cholmod_common& common);

}  // namespace mnk::linalg::cholmod_glue

#endif
