#include "manifold/knn.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/error.h"

namespace mnk::manifold {

namespace {

// Rows per block of the distance computation: keeps the block of squared distances near 32 MB.
Eigen::Index block_rows(Eigen::Index N) {
  return std::max<Eigen::Index>(1, std::min<Eigen::Index>(N, (Eigen::Index{1} << 22) / std::max<Eigen::Index>(N, 1)));
}

}  // namespace

IndexMatrix knn_exact(const Eigen::Ref<const RowMatrix>& X, int k) {
  const Eigen::Index N = X.rows(), n = X.cols();
  if (N < 1 || n < 1) throw InvalidInputError("knn: the sample set is empty (" + std::to_string(N) + " by " + std::to_string(n) + ")");
  if (k < 1 || k > N)
    throw InvalidInputError("knn: k = " + std::to_string(k) + " must lie in [1, N = " + std::to_string(N) + "]");
  require_finite(X, "sample");

  // Centring shrinks the norms and with them the cancellation error of the Gram trick.
  const Eigen::RowVectorXd mean = X.colwise().mean();
  const RowMatrix Y = X.rowwise() - mean;
  const Eigen::VectorXd sq = Y.rowwise().squaredNorm();
  const double max_sq = sq.maxCoeff();
  // Rounding of |a|^2 + |b|^2 - 2 a.b is below (n + 4) eps (|a|^2 + |b|^2) (a dot product bound).
  const double eps_n = (static_cast<double>(n) + 4.0) * std::numeric_limits<double>::epsilon();

  IndexMatrix result(N, k);
  const Eigen::Index B = block_rows(N);
  Eigen::MatrixXd D;
  Eigen::RowVectorXd dist(N);
  std::vector<double> heap;  // max-heap of the k smallest screened distances
  std::vector<std::pair<double, int>> cand;
  for (Eigen::Index b0 = 0; b0 < N; b0 += B) {
    const Eigen::Index nb = std::min(B, N - b0);
    D.noalias() = Y.middleRows(b0, nb) * Y.transpose();  // nb by N Gram block
    for (Eigen::Index r = 0; r < nb; ++r) {
      const Eigen::Index i = b0 + r;
      dist = (sq.transpose().array() + sq[i]) - 2.0 * D.row(r).array();
      heap.assign(dist.data(), dist.data() + k);
      std::make_heap(heap.begin(), heap.end());
      for (Eigen::Index j = k; j < N; ++j)
        if (dist[j] < heap.front()) {
          std::pop_heap(heap.begin(), heap.end());
          heap.back() = dist[j];
          std::push_heap(heap.begin(), heap.end());
        }
      // Every sample whose screened distance may, within rounding, undercut the k-th is ranked
      // by its exact distance.
      const double limit = heap.front() + 4.0 * eps_n * (sq[i] + max_sq);
      cand.clear();
      for (Eigen::Index j = 0; j < N; ++j)
        if (dist[j] <= limit) cand.emplace_back((X.row(i) - X.row(j)).squaredNorm(), static_cast<int>(j));
      std::sort(cand.begin(), cand.end());
      // Sample i itself has distance exactly 0; any other zero is a duplicate.
      for (const auto& c : cand) {
        if (c.first > 0.0) break;
        if (c.second != i)
          throw InvalidInputError("samples " + std::to_string(std::min<Eigen::Index>(i, c.second)) + " and " +
                                  std::to_string(std::max<Eigen::Index>(i, c.second)) +
                                  " are identical; remove duplicates before learning a manifold");
      }
      for (int a = 0; a < k; ++a) result(i, a) = cand[static_cast<std::size_t>(a)].second;
    }
  }
  return result;
}

int nearest_sample(const Eigen::Ref<const RowMatrix>& X, const Eigen::Ref<const Eigen::VectorXd>& x) {
  if (X.rows() < 1) throw InvalidInputError("nearest_sample: no samples");
  if (x.size() != X.cols())
    throw InvalidInputError("query has " + std::to_string(x.size()) + " components, samples have " +
                            std::to_string(X.cols()));
  Eigen::Index best = 0;
  (X.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return static_cast<int>(best);
}

}  // namespace mnk::manifold
