#include "spectrum/sliced_eigensolver.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "core/error.h"
#include "linalg/symmetric_eigs.h"
#include "spectrum/ritz_merge.h"

namespace mnk::spectrum {

namespace {

// ARPACK tolerance of the runs that repair a window which missed copies of a multiplet.
constexpr double kRepairTol = 1e-9;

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
  // `stream`: retries start from other pseudo-random vectors, so that a rerun is independent of
  // the run it checks (from one start, exact arithmetic finds one vector per eigenspace; the
  // other copies of a multiplet grow from rounding, so the same start tends to miss them again).
  // `deflate` (orthonormal columns, or empty): vectors the run must not find again; the operator
  // is then (I - Q Q') OP (I - Q Q'), whose spectrum is OP's on the complement of Q.
  auto run_arpack = [&](int slice, double sigma, int nev, int ncv, const Eigen::VectorXd* start, unsigned stream,
                        double tol, const Eigen::MatrixXd& deflate, bool vectors) {
    linalg::EigsOptions eo;
    eo.nev = nev;
    eo.ncv = ncv;
    eo.tol = tol;
    eo.max_restarts = o.max_restarts;
    eo.want_vectors = vectors;
    eo.start = start;
    eo.start_stream = stream;
    Eigen::VectorXd t(deflate.cols() > 0 ? n : 0);
    auto deflated = [&](const double* x, double* y) {
      t = Eigen::Map<const Eigen::VectorXd>(x, n);
      t -= deflate * (deflate.transpose() * t);
      op(t.data(), y);
      Eigen::Map<Eigen::VectorXd> ym(y, n);
      ym -= deflate * (deflate.transpose() * ym);
    };
    try {
      linalg::EigsResult r = deflate.cols() > 0
                                 ? linalg::eigs_shift_invert(n, sigma, deflated, linalg::LinearOp(), eo)
                                 : linalg::eigs_shift_invert(n, sigma, op, linalg::LinearOp(), eo);
      ++st.slices;
      st.op_applications += r.op_applications;
      st.restarts += r.restarts;
      return r;
    } catch (const ConvergenceError& e) {
      throw ConvergenceError(at_shift(slice, sigma) + e.what());
    }
  };

  RitzSet found;  // ascending; complete below the last accepted shift
  const double floor = 1e-6 * scale;    // below it, values compare absolutely (lambda_1 = 0)
  const double sigma0 = -1e-8 * scale;  // below lambda_1 = 0, close enough to make it dominant
  const int s = o.slicing ? o.slice_size : target;
  double sigma_accepted = sigma0;  // the last shift below which `found` is complete
  int nu_accepted = 0;             // its inertia
  int rounds = 0;       // repairs after a failed final verification

  // One window of the spectrum around sigma (inertia nu): ARPACK runs, each merged into `found`,
  // until the values below sigma are exactly the nu that Sylvester's law counts there. A run
  // that does not reach back to the values already found is rerun wider. When values are still
  // missing (copies of a multiplet that a run did not find), they lie above the last accepted
  // shift: a run from another start, centred in that interval and asking for all its values,
  // adds them (the merge keeps every copy any run found). `repair` starts with such a run.
  auto solve_window = [&](int slice, double& sigma, int& nu, int nev, const Eigen::VectorXd* start, bool repair) {
    const int have = static_cast<int>(found.values.size());
    const double top = have > 0 ? found.values.back() : 0.0;
    int ncv = 0;  // ARPACK's default, max(2 nev + 1, nev + 20): measured best for slices
    bool at_sigma = !repair;
    int moves = 0;
    RitzSet repaired;         // the repair runs of this window together: orthonormal vectors
    Eigen::MatrixXd spanned;  // their vectors, deflated from the next repair run
    for (int attempt = 0;; ++attempt) {
      double shift = sigma;
      int want = nev;
      if (!at_sigma) {
        shift = 0.5 * (sigma_accepted + sigma);
        factor_at(shift);
        const int inside = nu - nu_accepted;
        want = inside + 4 + inside / 8;
        start = nullptr;
      }
      want = std::min(want, n - 1);
      if (ncv > 0) ncv = std::min(std::max(ncv, want + 1), n);
      // Repairs run at a tight tolerance (copies of an exact multiplet grow from rounding, over
      // more iterations than a loose tolerance allows) and each is deflated by the vectors of
      // the repairs before it, so it must find eigenvectors they did not: the copies they missed.
      const double tol = at_sigma ? o.tol : (o.tol > 0 ? std::min(o.tol, kRepairTol) : 0.0);
      linalg::EigsResult r = run_arpack(slice, shift, want, ncv, start, static_cast<unsigned>(attempt), tol,
                                        at_sigma ? Eigen::MatrixXd() : spanned, keep_vectors || !at_sigma);
      RitzSet run;
      run.values.assign(r.values.data(), r.values.data() + r.values.size());
      for (double v : run.values) run.reach.push_back(std::abs(v - shift));
      if (keep_vectors || !at_sigma)
        for (Eigen::Index c = 0; c < r.vectors.cols(); ++c) run.vectors.push_back(r.vectors.col(c));
      if (!at_sigma) {
        // Orthogonal to the earlier repairs by construction: their union is one orthonormal set.
        RitzSet joined = repaired;
        for (std::size_t q = 0; q < run.values.size(); ++q) {
          const auto at = std::upper_bound(joined.values.begin(), joined.values.end(), run.values[q]) - joined.values.begin();
          joined.values.insert(joined.values.begin() + at, run.values[q]);
          joined.reach.insert(joined.reach.begin() + at, run.reach[q]);
          joined.vectors.insert(joined.vectors.begin() + at, run.vectors[q]);
        }
        repaired = std::move(joined);
        spanned.resize(n, static_cast<Eigen::Index>(repaired.vectors.size()));
        for (std::size_t q = 0; q < repaired.vectors.size(); ++q) spanned.col(static_cast<Eigen::Index>(q)) = repaired.vectors[q];
        run = repaired;
        if (!keep_vectors) run.vectors.clear();
      }
      found = merge_runs(found, run, floor, keep_vectors);
      int below =
          static_cast<int>(std::lower_bound(found.values.begin(), found.values.end(), sigma) - found.values.begin());
      // A shift on an eigenvalue (to rounding) makes the count below it ambiguous: step off.
      for (int step = 0; step < 4 && std::any_of(found.values.begin(), found.values.end(), [&](double v) {
             return std::abs(v - sigma) <= 1e-9 * std::max(std::abs(sigma), floor);
           }); ++step) {
        sigma -= 1e-4 * (sigma - (have > 0 ? top : sigma0)) + 1e-9 * std::max(std::abs(sigma), floor);
        nu = factor_at(sigma);
        below = static_cast<int>(std::lower_bound(found.values.begin(), found.values.end(), sigma) - found.values.begin());
      }
      if (below == nu) {
        if (keep_plan && !repair && at_sigma) {
          out.plan.shifts.push_back(sigma);
          out.plan.starts.push_back(r.vectors.rowwise().sum());
        }
        sigma_accepted = sigma;
        nu_accepted = nu;
        return;
      }
      if (below > nu || attempt >= 3 || want == n - 1)
        throw ConvergenceError(at_shift(slice, sigma) + std::to_string(below) + " values found below the shift, " +
                               "but its inertia is " + std::to_string(nu) +
                               (below > nu ? " (a run returned spurious values)" : "") + "; " +
                               std::to_string(std::min(below, nu)) + " of " + std::to_string(count) +
                               " eigenvalues converged");
      start = nullptr;
      if (at_sigma && have > 0 && r.values[0] > top && moves < 3) {
        // The shift went past a gap: move it halfway back to the known top, so that the values
        // beyond the gap do not end up at the edge of a widened window (Ritz values are accurate
        // to about tol times their distance from the shift).
        ++moves;
        --attempt;
        sigma = top + 0.5 * (sigma - top);
        nu = factor_at(sigma);
        const int below_new = std::max(0, nu - have);
        nev = 2 * (below_new + 1) + 2 + (below_new + 1) / 4;
        continue;
      }
      ++st.repairs;
      if (at_sigma && have > 0 && r.values[0] > top) {
        // Count exactly the values within reach: those in [top, sigma + (sigma - top)].
        double far = sigma + (sigma - top) * (1 + 1e-6);
        const int nu_far = factor_at(far);
        nev = std::max(nev + 2, nu_far - (have - 1) + 2);
        factor_at(sigma);  // restore the factorization at sigma
      } else {
        if (!at_sigma) ncv = 3 * want;
        at_sigma = false;
      }
    }
  };

  for (int slice = 0;; ++slice) {
    const int have = static_cast<int>(found.values.size());
    if (have >= target) {
      if (!verify) break;
      // Sylvester's count just above the computed range must equal the number of values in it.
      const auto& v = found.values;
      int j = count;
      const auto& r = found.reach;
      while (j > 1 && same_cluster(v[j - 1], r[j - 1], v[j], r[j], floor)) --j;
      double tau = 0.5 * (v[j - 1] + v[j]);
      int nu = factor_at(tau);
      if (nu == j) break;
      if (++rounds > 3)
        throw ConvergenceError("spectrum verification: " + std::to_string(nu) + " eigenvalues lie below " +
                               std::to_string(tau) + " but the slices found " + std::to_string(j) + " after " +
                               std::to_string(rounds - 1) + " repairs; " + std::to_string(std::min(nu, j)) +
                               " of " + std::to_string(count) + " eigenvalues converged");
      // A run missed copies of a multiplet above the last accepted shift: a window around tau
      // reaching back to that shift, from fresh starts, adds them.
      ++st.repairs;
      solve_window(-1, tau, nu, 0, nullptr, /*repair=*/true);
      continue;
    }
    // The bottom window is one-sided (nothing below it to reach back to, no wasted half), and
    // shift-invert at 0 separates the low eigenvalues well: it takes 15/8 of a slice, 60 values
    // at s = 32 (docs/spectrum.md, 2026-12-18: on the body 237 solves for k = 100 against 273 at
    // 53 values; 70 values saved more on that body but restart a 141-wide basis on others,
    // +43% time over 20 bodies).
    const int c = std::min(have == 0 && o.slicing ? s + 7 * s / 8 : s, target - have);
    const double top = have > 0 ? found.values.back() : 0.0;
    const bool warm_ok = warm && slice < static_cast<int>(warm->shifts.size());
    double sigma;
    if (have == 0) {
      sigma = sigma0;
    } else if (warm_ok && warm->shifts[slice] > top) {
      sigma = warm->shifts[slice];
    } else {
      // Eigenvalue counts grow about linearly on a surface (Weyl): extrapolate the spacing.
      const int w = std::min(have - 1, s);
      double spacing = w > 0 ? (top - found.values[have - 1 - w]) / w : 0.0;
      if (!(spacing > 0)) spacing = 1e-6 * scale;
      sigma = top + spacing * (0.5 * c + 0.5);
    }
    int nu = factor_at(sigma);
    int below_new = nu - have;
    if (have > 0) {
      // A shift far past the wanted range (a jump in density) would ask for too many values;
      // one in a gap of the spectrum (no new value below it) would find nothing new.
      // A dense cluster right after a gap may leave no shift with 1..2s new values below it:
      // the nearest shift with some new values below it is kept then.
      double good_sigma = 0.0;
      int good_nu = -1;
      for (int step = 0; step < 60 && (below_new > 2 * s || below_new <= 0); ++step) {
        if (below_new > 0) {
          good_sigma = sigma;
          good_nu = nu;
        } else if (good_nu >= 0) {
          break;
        }
        sigma = top + (below_new > 2 * s ? 0.5 : 2.0) * (sigma - top);
        nu = factor_at(sigma);
        below_new = nu - have;
      }
      if (below_new <= 0 && good_nu >= 0) {
        sigma = good_sigma;
        nu = factor_at(sigma);
        below_new = nu - have;
      }
      if (below_new <= 0)
        throw ConvergenceError(at_shift(slice, sigma) + "inertia " + std::to_string(nu) + " does not exceed the " +
                               std::to_string(have) + " eigenvalues already found: an earlier slice " +
                               "returned spurious values or the spectrum has a gap the shifts cannot cross");
    }
    // The nev values nearest sigma form a contiguous run of the spectrum. Reaching back to the
    // known top needs the below_new + 1 values beneath sigma and about as many above it.
    const int nev = have == 0 ? c : 2 * (below_new + 1) + 2 + (below_new + 1) / 4;
    const Eigen::VectorXd* start =
        warm_ok && static_cast<int>(warm->starts.size()) > slice && warm->starts[slice].size() == n
            ? &warm->starts[slice] : nullptr;
    solve_window(slice, sigma, nu, nev, start, /*repair=*/false);
  }

  if (o.want_vectors) {
    out.vectors.resize(n, count);
    for (int c = 0; c < count; ++c) out.vectors.col(c) = found.vectors[c].cwiseQuotient(sqrt_m);
  }
  out.values = Eigen::Map<const Eigen::VectorXd>(found.values.data(), count);
  return out;
}
}  // namespace mnk::spectrum
