#include "eval/body_measure.h"

#include <limits>

namespace mnk::eval {

Eigen::VectorXd measure_standard_items(const measure::Tape& tape, const MatrixX3d& V) {
  const auto& items = measure::standard_items();
  Eigen::VectorXd out = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(items.size()),
                                                  std::numeric_limits<double>::quiet_NaN());
  std::vector<int> tape_index, standard_index;
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (items[k].def.kind == measure::Kind::Conditioning) continue;
    const int t = tape.find_item(items[k].id);
    if (t < 0) continue;
    tape_index.push_back(t);
    standard_index.push_back(static_cast<int>(k));
  }
  const auto r = tape.measure(V, tape_index);
  for (std::size_t k = 0; k < r.results.size(); ++k)
    if (r.results[k].status == measure::ItemStatus::Ok) out[standard_index[k]] = r.results[k].value;
  return out;
}

}  // namespace mnk::eval
