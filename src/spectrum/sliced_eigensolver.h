// The smallest eigenvalues of a pencil K f = lambda diag(m) f (K symmetric PSD, m > 0) by
// ARPACK shift-invert Lanczos, either in one shift (the straightforward solve) or by spectrum
// slicing: several shifts, each asking for a few dozen eigenvalues around it. The runs are
// merged cluster by cluster (a run may miss copies of a multiplet, never invents values), and a
// shift is accepted only when the values found below it are exactly the count that the inertia
// of K - sigma M gives there (Sylvester); a final inertia count above the range proves that no
// eigenvalue was missed. Windows that come up short are rerun from other starts, deflated by
// the vectors of the reruns before them.
//
// The diagonal mass is folded into a standard problem, A = M^-1/2 K M^-1/2, so that ARPACK
// runs with B = I; eigenvectors are mapped back to M-orthonormal f.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "linalg/sparse_ldlt.h"
#include "spectrum/operators.h"

namespace mnk::spectrum {

struct SliceOptions {
  bool slicing = true;      // false: one shift below zero asking for all `count` values at once
  // Eigenvalues aimed at per slice (slicing only; the first slice 15/8 of it), >= 4. Keep it
  // above the largest multiplicity (symmetric meshes): smaller slices may fail to repair.
  int slice_size = 32;
  bool want_vectors = false;
  bool verify = true;       // final inertia count at the top of the computed range
  // ARPACK's residual tolerance (relative). Ritz values are accurate to about tol^2 / (relative
  // gap), Ritz vectors only to about tol, so 1e-9 gives eigenvalues to ~1e-15 and vectors to
  // ~1e-9. (Eigenvalues alone need less: see SpectrumOptions::tol.) Windows that missed copies
  // of a multiplet are repaired at 1e-9 whatever this is.
  double tol = 1e-9;
  int max_restarts = 3000;  // per ARPACK run
};

// What one solve leaves for the next solve of a similar pencil (a warm start): its shifts and,
// per shift, a starting vector (the sum of that slice's eigenvectors of A).
struct SlicePlan {
  std::vector<double> shifts;
  std::vector<Eigen::VectorXd> starts;
  bool empty() const { return shifts.empty(); }
};

struct SliceStats {
  int slices = 0;            // ARPACK runs
  int factorizations = 0;    // numeric LDL' factorizations (shifts tried + verification)
  int op_applications = 0;   // shift-invert solves
  int restarts = 0;
  int repairs = 0;           // windows rerun: wider, or for copies of a multiplet a run missed
};

struct SlicedEigs {
  Eigen::VectorXd values;   // `count` smallest eigenvalues, ascending
  Eigen::MatrixXd vectors;  // n by count, M-orthonormal, when asked for
  SliceStats stats;
  SlicePlan plan;           // filled when the solve kept vectors (warm start for the next body)
};

class SlicedEigensolver {
 public:
  // Analyses the pattern of K - sigma M once (the upper-triangle pattern of pencil_pattern()).
  explicit SlicedEigensolver(const linalg::SparseMatrix& pattern);

  // The `count` smallest eigenvalues (1 <= count < n). `warm` (optional) is the plan of a solve
  // of a similar pencil: its shifts are tried first and its vectors start the Lanczos runs;
  // a plan that does not fit only costs time, never correctness. ConvergenceError (with the
  // number of values converged) when ARPACK does not converge or the slices cannot be joined.
  SlicedEigs smallest(const Pencil& pencil, int count, const SliceOptions& options,
                      const SlicePlan* warm = nullptr, bool keep_plan = false);

 private:
  linalg::SparseMatrix shifted_;  // K - sigma M, values rewritten per shift
  std::vector<int> diag_;         // value index of each diagonal entry in shifted_
  linalg::SparseLdlt ldlt_;
};

}  // namespace mnk::spectrum
