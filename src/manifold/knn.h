// Exact k nearest neighbours of high-dimensional samples (Algorithm 6.1, first step), by brute
// force: squared distances come from one matrix product per block of rows (BLAS-3 work), and
// the few candidates near the k-th distance are re-ranked with directly computed distances, so
// that the cancellation of |a|^2 + |b|^2 - 2 a.b cannot change the result.
#pragma once

#include "manifold/dense_types.h"

namespace mnk::manifold {

// X  N by n samples, one per row, all finite and pairwise distinct.
// Returns N by k indices: row i lists sample i first, then its k - 1 nearest other samples by
// ascending Euclidean distance (ties broken by the smaller index). 1 <= k <= N.
// InvalidInputError on non-finite input, k out of range or two identical samples (named).
IndexMatrix knn_exact(const Eigen::Ref<const RowMatrix>& X, int k);

// Index of the sample nearest to x (length n), by direct distances; ties to the smaller index.
int nearest_sample(const Eigen::Ref<const RowMatrix>& X, const Eigen::Ref<const Eigen::VectorXd>& x);

}  // namespace mnk::manifold
