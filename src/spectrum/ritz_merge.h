// The union of the Ritz values of two shift-invert Lanczos runs over overlapping windows of one
// spectrum (the merge step of SlicedEigensolver), and the test of when two values are one.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mnk::spectrum {

// Relative distance under which two Ritz values (of one run or of two) count as one cluster:
// one eigenvalue seen twice, or copies of a multiplet.
constexpr double kMatchTol = 1e-7;

// Eigenvalues found so far, ascending, with orthonormal eigenvectors when kept.
struct RitzSet {
  std::vector<double> values;
  std::vector<double> reach;  // per value: its distance from the shift of the run that found it
  std::vector<Eigen::VectorXd> vectors;
};

// Whether the adjacent values lo <= hi (reach: the distances from the shifts of the runs that
// found them) belong to one cluster. A shift-invert Ritz value is accurate relative to its
// distance from its run's shift, not relative to its own size: with OP = (A - sigma)^-1 and
// ARPACK's residual test |r| <= tol |theta|, lambda is off by up to tol |lambda - sigma|. So the
// values compare relative to the largest of their sizes, their reaches and `floor` (an absolute
// scale for values near zero). Comparing near-zero values absolutely against `floor` alone split
// lambda_1 = 0 in two when a repair run centred far above zero saw it at its window's edge.
bool same_cluster(double lo, double lo_reach, double hi, double hi_reach, double floor);

// The union of two runs' results. Converged Ritz pairs (orthonormal vectors, small residuals)
// never invent values, so m Ritz values in a cluster prove m eigenvalues there, but a run may
// miss copies of an exact multiplet: from one start vector, exact arithmetic finds one vector
// per eigenspace, and the other copies grow only from rounding. So each cluster is taken whole
// from the run that found more copies of it; one run then supplies all the vectors of an
// eigenspace, which stay orthogonal. On ties the run whose shift lies nearer wins: shift-invert
// Ritz values converge fastest near the shift, those at a window's edge are the least accurate.
RitzSet merge_runs(const RitzSet& a, const RitzSet& b, double floor, bool with_vectors);

}  // namespace mnk::spectrum
