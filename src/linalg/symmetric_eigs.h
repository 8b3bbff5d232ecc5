// A few eigenpairs of large sparse symmetric (generalized) problems through ARPACK-ng's
// implicitly restarted Lanczos (dsaupd/dseupd reverse communication).
//
// Thread-safety: ARPACK is not reentrant (its state lives in Fortran SAVE variables), so the
// functions below serialize their solves process-wide; callers may call them from any thread,
// but solves never run in parallel. The operator callbacks must not start another solve.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace mnk::linalg {

// y = Op(x) for vectors of length n. x and y never alias.
using LinearOp = std::function<void(const double* x, double* y)>;

struct EigsOptions {
  int nev = 6;                   // eigenpairs wanted, 1 <= nev < n
  int ncv = 0;                   // Lanczos basis size; 0 = min(n, max(2 nev + 1, nev + 20))
  double tol = 0.0;              // relative accuracy of the Ritz values; 0 = machine precision
  int max_restarts = 3000;
  bool want_vectors = false;
  const Eigen::VectorXd* start = nullptr;  // optional starting vector (warm start), length n
  // Without `start`: the stream of the fixed pseudo-random starting vector. A solve depends on
  // its problem and this number only; a retry that must be independent of a failed run (one
  // that missed a copy of a multiplet) asks for another stream.
  unsigned start_stream = 0;
};

struct EigsResult {
  Eigen::VectorXd values;   // nev eigenvalues, ascending
  Eigen::MatrixXd vectors;  // n by nev (B-orthonormal for generalized problems), if wanted
  int restarts = 0;
  int op_applications = 0;
};

// Eigenvalues of A x = lambda B x nearest to sigma (shift-invert mode): `solve_shifted` applies
// (A - sigma B)^{-1}, `apply_b` applies B (symmetric positive definite). Pass an empty apply_b
// for the standard problem (B = I). ConvergenceError names how many values converged.
EigsResult eigs_shift_invert(int n, double sigma, const LinearOp& solve_shifted,
                             const LinearOp& apply_b, const EigsOptions& options);

// Eigenvalues of the standard problem A x = lambda x at one end of the spectrum:
// which = "SA" (smallest algebraic), "LA", "SM" or "LM".
EigsResult eigs_regular(int n, const LinearOp& apply_a, const char* which,
                        const EigsOptions& options);

}  // namespace mnk::linalg
