#include "adjust/item_measurer.h"

#include <limits>

namespace mnk::adjust {

int ItemMeasurer::find(const std::string& id) const {
  const auto& all = items();
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].id == id) return static_cast<int>(i);
  return -1;
}

TapeMeasurer::TapeMeasurer(std::shared_ptr<const measure::Tape> tape, Eigen::Index n_vertices)
    : tape_(std::move(tape)), n_vertices_(n_vertices) {
  const auto& postures = tape_->item_mesh_postures();
  for (const auto& def : tape_->items()) {
    ItemInfo info;
    info.posture = postures[items_.size()];
    info.id = def.id;
    info.unit = def.unit;
    info.iso_limit = measure::iso_limit_mm(def.iso_class);
    info.measurable = def.def.kind != measure::Kind::Conditioning;
    items_.push_back(std::move(info));
  }
}

namespace {
std::vector<ItemValue> values_of(const measure::MeasureResult& r, const std::vector<int>& items) {
  std::vector<ItemValue> out(items.size());
  for (std::size_t k = 0; k < items.size(); ++k) {
    if (r.results[k].status == measure::ItemStatus::Ok) {
      out[k].value = r.results[k].value;
    } else {
      out[k].value = std::numeric_limits<double>::quiet_NaN();
      out[k].why = r.results[k].message.empty() ? measure::item_status_name(r.results[k].status) : r.results[k].message;
    }
  }
  return out;
}
}  // namespace

std::vector<ItemValue> TapeMeasurer::measure(const MatrixX3d& V, const std::vector<int>& items) const {
  return values_of(tape_->measure(V, items), items);
}

bool TapeMeasurer::vertex_gradients(const MatrixX3d& V, const std::vector<int>& items, std::vector<ItemValue>& values,
                                    std::vector<measure::ItemGradient>& gradients) const {
  values = values_of(tape_->measure_with_gradients(V, items, gradients), items);
  return true;
}

}  // namespace mnk::adjust
