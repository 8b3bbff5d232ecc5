// The one thing the adjustment needs from a tape: the values of a set of items on a body in
// rest pose (template topology). Kept this narrow so that any tape plugs in: the standing
// 29-item tape of src/measure today (TapeMeasurer), a posture-aware tape that poses the rest
// body before it measures (its measure() does the posing; the finite-difference Jacobian of
// adjuster.h then differentiates through the posing as well).
//
// Analytic derivatives, where a tape has them, come through vertex_gradients(): the values and
// the (sparse) gradient of each item with respect to the rest vertex positions, in one pass. A
// posed tape computes its gradient on the posed body (measure::Tape::measure_with_gradients)
// and maps it back through the per-vertex skinning matrices of its posture,
// g_rest(v) = A_v^T g_posed(v) (measure::VertexGradient::pull_back; posing is linear in the rest
// vertices for fixed joint transforms). The default says "none" and the adjuster differentiates
// numerically; so it does for each item whose gradient is not available.
//
// Thread-safety: implementations are immutable; measure() may be called from several threads.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "measure/tape.h"
#include "mesh/tri_mesh.h"

namespace mnk::adjust {

struct ItemInfo {
  std::string id;           // "waist_circumference"
  std::string unit;         // "mm", "kg"
  double iso_limit = 0;     // ISO 20685 maximum allowable error in `unit`; 0 when none
  bool measurable = true;   // false for model inputs such as gender and age
  // The posture the tape poses the body into for this item ("" = the body as given): items of
  // one posture measured together share its posing, which the adjuster's probes use.
  std::string posture;
};

struct ItemValue {
  double value = 0;     // NaN when the tape could not take the item
  std::string why;      // empty when the value is finite
};

class ItemMeasurer {
 public:
  virtual ~ItemMeasurer() = default;
  virtual const std::vector<ItemInfo>& items() const = 0;
  virtual Eigen::Index vertex_count() const = 0;
  // Values of items[k] (indices into items()) on the rest body V (#V by 3, mm, body frame).
  virtual std::vector<ItemValue> measure(const MatrixX3d& V, const std::vector<int>& items) const = 0;
  // Analytic hook (see the header comment): the values of items on V (as measure()) and one
  // gradient per item (ItemGradient::available false where it has none), or false when this
  // measurer has no derivatives at all (the default).
  virtual bool vertex_gradients(const MatrixX3d& V, const std::vector<int>& items, std::vector<ItemValue>& values,
                                std::vector<measure::ItemGradient>& gradients) const {
    (void)V, (void)items, (void)values, (void)gradients;
    return false;
  }
  // Index of item `id`, or -1.
  virtual int find(const std::string& id) const;
};

// The standing tape of src/measure.
class TapeMeasurer final : public ItemMeasurer {
 public:
  TapeMeasurer(std::shared_ptr<const measure::Tape> tape, Eigen::Index n_vertices);
  const std::vector<ItemInfo>& items() const override { return items_; }
  Eigen::Index vertex_count() const override { return n_vertices_; }
  std::vector<ItemValue> measure(const MatrixX3d& V, const std::vector<int>& items) const override;
  bool vertex_gradients(const MatrixX3d& V, const std::vector<int>& items, std::vector<ItemValue>& values,
                        std::vector<measure::ItemGradient>& gradients) const override;
  // By id or alias (the protocol table's ANSUR II column ids have the thesis ids as aliases).
  int find(const std::string& id) const override { return tape_->find_item(id); }

 private:
  std::shared_ptr<const measure::Tape> tape_;
  Eigen::Index n_vertices_;
  std::vector<ItemInfo> items_;
};

}  // namespace mnk::adjust
