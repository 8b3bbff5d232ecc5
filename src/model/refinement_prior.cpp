#include "model/refinement_prior.h"

#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <thread>

#include "core/error.h"

namespace mnk::model {

RefinementPrior compute_refinement_prior(const SampleBasis& basis, const std::vector<int32_t>& samples,
                                         const measure::Tape& tape, const std::vector<int>& items, int threads) {
  const Eigen::Index r = basis.rank(), q = static_cast<Eigen::Index>(items.size());
  const auto n = static_cast<Eigen::Index>(samples.size());
  if (n < 2) throw InvalidInputError("the refinement prior needs at least 2 samples");
  Eigen::MatrixXd C(n, r);
  for (Eigen::Index j = 0; j < n; ++j) C.row(j) = basis.coefficients.matrix().row(samples[static_cast<std::size_t>(j)]).cast<double>();
  const Eigen::RowVectorXd mean = C.colwise().mean();
  const Eigen::MatrixXd centred = C.rowwise() - mean;
  const Eigen::MatrixXd L = centred.transpose() * centred / static_cast<double>(n - 1);

  // One finite-difference step of one standard deviation along each code direction: large
  // enough to be above the tape's slicing noise, small enough for the near-linear items.
  auto measure = [&](const Eigen::VectorXd& c) {
    const measure::MeasureResult m = tape.measure(basis.decode(c.cast<float>()), items);
    Eigen::VectorXd v(q);
    for (Eigen::Index k = 0; k < q; ++k) {
      const auto& res = m.results[static_cast<std::size_t>(k)];
      if (res.status != measure::ItemStatus::Ok)
        throw MeshError("refinement prior: the tape cannot measure " + tape.items()[static_cast<std::size_t>(items[k])].id +
                        " on a body near the mean: " + res.message);
      v[k] = res.value;
    }
    return v;
  };
  const Eigen::VectorXd c0 = mean.transpose();
  const Eigen::VectorXd m0 = measure(c0);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(q, r);
  std::atomic<Eigen::Index> next{0};
  std::exception_ptr error;
  std::mutex mutex;
  auto work = [&] {
    for (Eigen::Index d = next++; d < r; d = next++) {
      const double h = std::sqrt(L(d, d));
      if (!(h > 0)) continue;  // a direction this gender does not use
      try {
        Eigen::VectorXd c = c0;
        c[d] += h;
        J.col(d) = (measure(c) - m0) / h;
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, threads); ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  RefinementPrior p;
  p.LJt = L * J.transpose();
  p.JLJt = J * p.LJt;
  return p;
}

}  // namespace mnk::model
