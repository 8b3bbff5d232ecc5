#include "linalg/symmetric_eigs.h"

#include <arpack/arpack.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/splitmix64.h"

namespace mnk::linalg {

namespace {

// ARPACK's info = 3 ("no shifts could be applied"): its documented remedy is a larger ncv.
struct NoShiftsError : ConvergenceError {
  using ConvergenceError::ConvergenceError;
};

std::string arpack_message(const char* routine, int info) {
  return std::string("ARPACK ") + routine + " failed with info = " + std::to_string(info);
}

// ARPACK's own random start (info = 0) draws from a seed shared by the whole process, so a
// solve's result would depend on how many solves ran before it (a model build would then
// depend on its thread count). A fixed pseudo-random vector (splitmix64) makes every solve
// depend on its problem only; random rather than constant, so that no symmetry class of
// eigenvectors is missed.
void fill_start(std::vector<double>& resid, unsigned stream) {
  SplitMix64 rng(0x6A09E667F3BCC909ull + 0xD1B54A32D192ED03ull * stream);
  for (double& x : resid) x = rng.centered_unit();
}

// One reverse-communication driver for both modes. mode 1: OP = A; mode 3: OP = (A - sB)^{-1} B.
EigsResult run(int n, int mode, double sigma, const LinearOp& op, const LinearOp& apply_b,
               const char* which, const EigsOptions& o) {
  if (n <= 1) throw InvalidInputError("an eigenproblem needs at least 2 unknowns, got " + std::to_string(n));
  if (o.nev < 1 || o.nev >= n)
    throw InvalidInputError("asked for " + std::to_string(o.nev) + " eigenvalues of a problem of size " +
                            std::to_string(n) + "; ARPACK needs 1 <= nev < n");
  const bool generalized = static_cast<bool>(apply_b);
  int ncv = o.ncv > 0 ? o.ncv : std::max(2 * o.nev + 1, o.nev + 20);
  ncv = std::min(ncv, n);
  if (ncv <= o.nev) throw InvalidInputError("ncv must exceed nev");

  const char bmat[2] = {generalized ? 'G' : 'I', 0};
  std::vector<double> resid(static_cast<std::size_t>(n), 0.0);
  int info = 1;  // always our own starting vector (below)
  if (o.start) {
    if (o.start->size() != n) throw InvalidInputError("starting vector has the wrong length");
    std::copy(o.start->data(), o.start->data() + n, resid.begin());
  } else {
    fill_start(resid, o.start_stream);
  }
  std::vector<double> v(static_cast<std::size_t>(n) * ncv), workd(3 * static_cast<std::size_t>(n));
  const int lworkl = ncv * (ncv + 8);
  std::vector<double> workl(static_cast<std::size_t>(lworkl));
  int iparam[11] = {0}, ipntr[14] = {0};
  iparam[0] = 1;  // exact shifts
  iparam[2] = o.max_restarts;
  iparam[6] = mode;

  EigsResult result;
  std::vector<double> tmp(static_cast<std::size_t>(n));
  int ido = 0;
  for (;;) {
    dsaupd_c(&ido, bmat, n, which, o.nev, o.tol, resid.data(), ncv, v.data(), n, iparam, ipntr,
             workd.data(), workl.data(), lworkl, &info);
    double* x = workd.data() + ipntr[0] - 1;  // ipntr holds Fortran (1-based) offsets
    double* y = workd.data() + ipntr[1] - 1;
    if (ido == -1 || ido == 1) {
      if (mode == 3 && generalized) {
        if (ido == -1) {  // y = (A - sB)^{-1} B x
          apply_b(x, tmp.data());
          op(tmp.data(), y);
        } else {          // B x is already in workd(ipntr(3))
          op(workd.data() + ipntr[2] - 1, y);
        }
      } else {
        op(x, y);
      }
      ++result.op_applications;
    } else if (ido == 2) {
      apply_b(x, y);
    } else {
      break;
    }
  }
  result.restarts = iparam[2];
  if (info == 1)
    throw ConvergenceError("ARPACK reached " + std::to_string(o.max_restarts) + " restarts with " +
                           std::to_string(iparam[4]) + " of " + std::to_string(o.nev) +
                           " eigenvalues converged");
  if (info == 3)
    throw NoShiftsError("ARPACK could not apply shifts (ncv = " + std::to_string(ncv) +
                           " too small?); " + std::to_string(iparam[4]) + " of " +
                           std::to_string(o.nev) + " eigenvalues converged");
  if (info < 0) throw SolverError(arpack_message("dsaupd", info));

  std::vector<int> select(static_cast<std::size_t>(ncv), 0);
  std::vector<double> d(static_cast<std::size_t>(o.nev));
  std::vector<double> z(o.want_vectors ? static_cast<std::size_t>(n) * o.nev : 1);
  dseupd_c(o.want_vectors ? 1 : 0, "A", select.data(), d.data(), z.data(), n, sigma, bmat, n, which,
           o.nev, o.tol, resid.data(), ncv, v.data(), n, iparam, ipntr, workd.data(), workl.data(),
           lworkl, &info);
  if (info != 0) throw SolverError(arpack_message("dseupd", info));
  const int converged = iparam[4];
  if (converged < o.nev)
    throw ConvergenceError("ARPACK converged " + std::to_string(converged) + " of " +
                           std::to_string(o.nev) + " eigenvalues");

  // Ascending order, with vectors permuted alongside.
  std::vector<int> order(static_cast<std::size_t>(o.nev));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
  result.values.resize(o.nev);
  if (o.want_vectors) result.vectors.resize(n, o.nev);
  for (int k = 0; k < o.nev; ++k) {
    result.values[k] = d[order[k]];
    if (o.want_vectors)
      result.vectors.col(k) = Eigen::Map<const Eigen::VectorXd>(z.data() + static_cast<std::size_t>(order[k]) * n, n);
  }
  return result;
}

// ARPACK keeps its reverse-communication state in Fortran SAVE variables, so two solves may not
// overlap anywhere in the process: every solve holds this lock from its first dsaupd call to
// its dseupd. (Measured: two SpectrumBatch threads crash inside dsapps without it.)
std::mutex& arpack_mutex() {
  static std::mutex m;
  return m;
}

// Retries with a doubled Lanczos basis (twice at most) when ARPACK could not apply shifts.
EigsResult run_with_retry(int n, int mode, double sigma, const LinearOp& op, const LinearOp& apply_b,
                          const char* which, EigsOptions o) {
  for (int attempt = 0;; ++attempt) {
    try {
      std::lock_guard<std::mutex> lock(arpack_mutex());
      return run(n, mode, sigma, op, apply_b, which, o);
    } catch (const NoShiftsError&) {
      const int ncv = o.ncv > 0 ? o.ncv : std::max(2 * o.nev + 1, o.nev + 20);
      if (attempt == 2 || ncv >= n) throw;
      o.ncv = std::min(n, 2 * ncv);
    }
  }
}

}  // namespace

EigsResult eigs_shift_invert(int n, double sigma, const LinearOp& solve_shifted,
                             const LinearOp& apply_b, const EigsOptions& options) {
  return run_with_retry(n, 3, sigma, solve_shifted, apply_b, "LM", options);
}

EigsResult eigs_regular(int n, const LinearOp& apply_a, const char* which, const EigsOptions& options) {
  const std::string w = which ? which : "";
  if (w != "SA" && w != "LA" && w != "SM" && w != "LM")
    throw InvalidInputError("eigs_regular: 'which' must be SA, LA, SM or LM");
  return run_with_retry(n, 1, 0.0, apply_a, LinearOp(), which, options);
}

}  // namespace mnk::linalg
