#include "spectrum/sliced_eigensolver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"
#include "linalg/symmetric_eigs.h"

namespace mnk::spectrum {

namespace {

// Relative distance under which two eigenvalues count as one cluster (a multiplet).
constexpr double kClusterTol = 1e-9;
// Relative disagreement at which two slices' values of one global index count as different.
constexpr double kMatchTol = 1e-7;

struct Run {
  Eigen::VectorXd values;  // ascending
  Eigen::MatrixXd g;       // eigenvectors of A (orthonormal), when kept
  int lo = 0;              // global index of values[0]
};

std::string at_shift(int slice, double sigma) {
  return "spectrum slice " + std::to_string(slice) + " (shift " + std::to_string(sigma) + "): ";
}

}  // namespace

SlicedEigensolver::SlicedEigensolver(const linalg::SparseMatrix& pattern) : shifted_(pattern) {
  if (pattern.rows() != pattern.cols()) throw InvalidInputError("pencil pattern must be square");
  shifted_.makeCompressed();
  const int n = static_cast<int>(shifted_.rows());
  diag_.assign(static_cast<std::size_t>(n), -1);
  for (int c = 0; c < n; ++c)
    for (int k = shifted_.outerIndexPtr()[c]; k < shifted_.outerIndexPtr()[c + 1]; ++k)
      if (shifted_.innerIndexPtr()[k] == c) diag_[c] = k;
  for (int c = 0; c < n; ++c)
    if (diag_[c] < 0) throw InvalidInputError("pencil pattern lacks diagonal entry " + std::to_string(c));
  ldlt_.analyze(shifted_);
}

SlicedEigs SlicedEigensolver::smallest(const Pencil& pencil, int count, const SliceOptions& o,
                                       const SlicePlan* warm, bool keep_plan) {
  const auto& K = pencil.K;
  const int n = static_cast<int>(shifted_.rows());
  if (K.rows() != n || K.cols() != n || K.nonZeros() != shifted_.nonZeros() ||
      std::memcmp(K.outerIndexPtr(), shifted_.outerIndexPtr(), sizeof(int) * (n + 1)) != 0 ||
      std::memcmp(K.innerIndexPtr(), shifted_.innerIndexPtr(), sizeof(int) * K.nonZeros()) != 0)
    throw TopologyError("the pencil's sparsity pattern differs from the one this solver analysed");
  if (pencil.mass.size() != n || !(pencil.mass.array() > 0).all())
    throw InvalidInputError("the mass diagonal must have n positive entries");
  if (count < 1 || count >= n)
    throw RangeError("asked for " + std::to_string(count) + " eigenvalues of a pencil of size " +
                     std::to_string(n) + "; at most n - 1 = " + std::to_string(n - 1) + " can be computed");
  if (o.slicing && o.slice_size < 4) throw InvalidInputError("slice_size must be at least 4");

  // One value beyond `count` lets the final inertia check sit in the gap above the range.
  const bool verify = o.verify && count + 1 < n;
  const int target = verify ? count + 1 : count;
  const bool keep_vectors = o.want_vectors || keep_plan;
  const Eigen::VectorXd sqrt_m = pencil.mass.cwiseSqrt();
  double scale = 0.0;  // Gershgorin: lambda_max <= 2 scale
  for (int i = 0; i < n; ++i) scale = std::max(scale, K.valuePtr()[diag_[i]] / pencil.mass[i]);
  if (!(scale > 0)) throw MeshError("the pencil's stiffness matrix is zero");

  SlicedEigs out;
  SliceStats& st = out.stats;
  auto factor_at = [&](double& sigma) -> int {
    for (int attempt = 0;; ++attempt) {
      std::copy(K.valuePtr(), K.valuePtr() + K.nonZeros(), shifted_.valuePtr());
      for (int i = 0; i < n; ++i) shifted_.valuePtr()[diag_[i]] -= sigma * pencil.mass[i];
      try {
        ++st.factorizations;
        ldlt_.factorize(shifted_);
        return static_cast<int>(ldlt_.negative_pivots());
      } catch (const SolverError&) {
        if (attempt == 3) throw;
        sigma += 1e-7 * scale;  // the shift sat on an eigenvalue: step off it
      }
    }
  };
  auto op = [&](const double* x, double* y) {
    Eigen::Map<Eigen::VectorXd> ym(y, n);
    ym = sqrt_m.cwiseProduct(Eigen::Map<const Eigen::VectorXd>(x, n));
    ldlt_.solve_in_place(ym);
    ym.array() *= sqrt_m.array();
  };
  auto run_arpack = [&](int slice, double sigma, int nev, int ncv, const Eigen::VectorXd* start) {
    linalg::EigsOptions eo;
    eo.nev = nev;
    eo.ncv = ncv;
    eo.tol = o.tol;
    eo.max_restarts = o.max_restarts;
    eo.want_vectors = keep_vectors;
    eo.start = start;
    try {
      linalg::EigsResult r = linalg::eigs_shift_invert(n, sigma, op, linalg::LinearOp(), eo);
      ++st.slices;
      st.op_applications += r.op_applications;
      st.restarts += r.restarts;
      return r;
    } catch (const ConvergenceError& e) {
      throw ConvergenceError(at_shift(slice, sigma) + e.what());
    }
  };

  std::vector<double> vals(static_cast<std::size_t>(target), 0.0);
  Eigen::MatrixXd G;
  if (keep_vectors) G.resize(n, target);
  int covered = 0;
  const double sigma0 = -1e-8 * scale;  // below lambda_1 = 0, close enough to make it dominant
  const int s = o.slicing ? o.slice_size : target;
  int round = 0;  // re-slicing rounds after a failed verification

  for (int slice = 0;; ++slice) {
    if (covered >= target) {
      if (!verify) break;
      // Sylvester's count just above the computed range must equal the number of values in it.
      int j = count;
      while (j > 1 && vals[j] - vals[j - 1] <= kClusterTol * std::abs(vals[j])) --j;
      double tau = 0.5 * (vals[j - 1] + vals[j]);
      const int nu = factor_at(tau);
      if (nu == j) break;
      if (++round > 2)
        throw ConvergenceError("spectrum verification: " + std::to_string(nu) + " eigenvalues lie below " +
                               std::to_string(tau) + " but the slices found " + std::to_string(j) +
                               " after " + std::to_string(round - 1) + " repairs; " +
                               std::to_string(std::min(nu, j)) + " of " + std::to_string(count) +
                               " eigenvalues converged");
      // A Lanczos run missed a value (a copy of a multiplet) above the last shift. Solve the top
      // of the range again from fresh random starts; the overlap check heals the list.
      covered = std::max(1, std::min(j, nu) - std::max(2, s / 2));
      ++st.repairs;
      continue;
    }
    const int c = std::min(s, target - covered);
    const double top = covered > 0 ? vals[covered - 1] : 0.0;
    const bool warm_ok = warm && round == 0 && slice < static_cast<int>(warm->shifts.size());
    double sigma;
    if (covered == 0) {
      sigma = sigma0;
    } else if (warm_ok && warm->shifts[slice] > top) {
      sigma = warm->shifts[slice];
    } else {
      // Eigenvalue counts grow about linearly on a surface (Weyl): extrapolate the spacing.
      const int w = std::min(covered - 1, s);
      double spacing = w > 0 ? (top - vals[covered - 1 - w]) / w : 0.0;
      if (!(spacing > 0)) spacing = 1e-6 * scale;
      sigma = top + spacing * (0.5 * c + 0.5);
    }
    int nu = factor_at(sigma);
    int below_new = nu - covered;
    if (covered > 0) {
      // A shift far past the wanted range (a jump in density) would ask for too many values;
      // one in a gap of the spectrum (no new value below it) would find nothing new.
      for (int step = 0; step < 60 && (below_new > 2 * s || below_new <= 0); ++step) {
        sigma = top + (below_new > 2 * s ? 0.5 : 2.0) * (sigma - top);
        nu = factor_at(sigma);
        below_new = nu - covered;
      }
      if (below_new < 0)
        throw ConvergenceError(at_shift(slice, sigma) + "inertia " + std::to_string(nu) +
                               " is below the " + std::to_string(covered) +
                               " eigenvalues already found: an earlier slice returned spurious values");
    }
    // The nev values nearest sigma form a contiguous run of the spectrum. Reaching back to the
    // known top needs the below_new + 1 values beneath sigma and about as many above it.
    int nev = covered == 0 ? c : 2 * (below_new + 1) + 2 + (below_new + 1) / 4;
    int ncv = 0;  // ARPACK's default, max(2 nev + 1, nev + 20): measured best for slices
    const Eigen::VectorXd* start =
        warm_ok && static_cast<int>(warm->starts.size()) > slice && warm->starts[slice].size() == n
            ? &warm->starts[slice] : nullptr;
    Eigen::VectorXd first_try;  // values of a run whose overlap disagreed, and its first index
    int first_lo = -1;

    for (int attempt = 0;; ++attempt) {
      nev = std::min(nev, n - 1);
      if (ncv > 0) ncv = std::min(ncv, n);
      linalg::EigsResult r = run_arpack(slice, sigma, nev, ncv, start);
      const int b = static_cast<int>((r.values.array() < sigma).count());
      const int lo = nu - b;
      std::string problem;
      int mismatch = -1;
      if (lo < 0) {
        problem = "more values below the shift than its inertia " + std::to_string(nu);
      } else if (covered > 0 && lo > covered - 1) {
        problem = "the slice does not reach back to the values already found";
      } else if (lo + nev <= covered) {
        problem = "the slice found nothing new";
      } else {
        for (int idx = lo; idx < covered && mismatch < 0; ++idx) {
          const double a = vals[idx], v = r.values[idx - lo];
          if (std::abs(a - v) > kMatchTol * std::max({std::abs(a), std::abs(v), top})) mismatch = idx;
        }
      }
      int seam = covered;
      if (mismatch >= 0) {
        // Either run may have missed a copy of a multiplet. A second, freshly started run that
        // reproduces this one outvotes the older list, which is then replaced from `mismatch` on.
        const bool confirmed = first_lo == lo && first_try.size() == r.values.size() &&
                               ((first_try - r.values).array().abs() <=
                                kMatchTol * std::max(std::abs(top), r.values.cwiseAbs().maxCoeff())).all();
        if (confirmed) {
          seam = mismatch;
        } else if (attempt < 3) {
          first_try = r.values;
          first_lo = lo;
          ncv = 3 * nev;
          start = nullptr;
          continue;
        } else {
          problem = "slices disagree at eigenvalue " + std::to_string(mismatch) + " (" +
                    std::to_string(vals[mismatch]) + " vs " + std::to_string(r.values[mismatch - lo]) + ")";
        }
      }
      if (!problem.empty()) {
        if (attempt >= 3 || nev == n - 1)
          throw ConvergenceError(at_shift(slice, sigma) + problem + "; " + std::to_string(covered) + " of " +
                                 std::to_string(count) + " eigenvalues converged");
        if (covered > 0 && lo > covered - 1) {
          // Count exactly the values within reach: those in [top, sigma + (sigma - top)].
          double far = sigma + (sigma - top) * (1 + 1e-6);
          const int nu_far = factor_at(far);
          nev = nu_far - (covered - 1) + 2;
          nu = factor_at(sigma);  // restore the factorization at sigma
        } else {
          nev = nev * 3 / 2 + 2;
        }
        start = nullptr;
        continue;
      }
      // Take the new values from the seam on; when vectors matter, move the seam down to the
      // start of a multiplet that straddles it so that one run supplies the whole eigenspace.
      if (keep_vectors)
        while (seam > lo && seam < lo + nev &&
               r.values[seam - lo] - r.values[seam - 1 - lo] <=
                   kClusterTol * std::max(std::abs(r.values[seam - lo]), scale * 1e-12))
          --seam;
      const int end = std::min(lo + nev, target);
      for (int idx = seam; idx < end; ++idx) {
        vals[idx] = r.values[idx - lo];
        if (keep_vectors) G.col(idx) = r.vectors.col(idx - lo);
      }
      covered = end;
      if (keep_plan && round == 0) {
        out.plan.shifts.push_back(sigma);
        out.plan.starts.push_back(r.vectors.rowwise().sum());
      }
      break;
    }
  }

  out.values = Eigen::Map<const Eigen::VectorXd>(vals.data(), count);
  if (o.want_vectors) out.vectors = sqrt_m.cwiseInverse().asDiagonal() * G.leftCols(count);
  return out;
}

}  // namespace mnk::spectrum
