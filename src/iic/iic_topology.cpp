#include "iic/iic_topology.h"

#include <string>

#include "core/error.h"

namespace mnk::iic {

IicTopology::IicTopology(const MatrixX3i& F, Eigen::Index n_vertices)
    : topology_(F, n_vertices), dual_(dual_edges(topology_)) {
  if (F.rows() == 0) throw InvalidInputError("IIC needs a mesh with at least one face");
  dual_of_face_.assign(static_cast<std::size_t>(3 * F.rows()), -1);
  for (std::size_t i = 0; i < dual_.size(); ++i) {
    dual_of_face_[static_cast<std::size_t>(3 * dual_[i].R + dual_[i].kR)] = static_cast<int32_t>(i);
    dual_of_face_[static_cast<std::size_t>(3 * dual_[i].L + dual_[i].kL)] = static_cast<int32_t>(i);
  }
  default_tree_ = spanning_tree(0);
  if (static_cast<Eigen::Index>(default_tree_.size()) + 1 != F.rows())
    throw TopologyError("IIC needs edge-connected faces: face 0 reaches only " +
                        std::to_string(default_tree_.size() + 1) + " of " + std::to_string(F.rows()) +
                        " faces (decode each connected part on its own)");
  std::vector<char> used(static_cast<std::size_t>(n_vertices), 0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(F(f, k))] = 1;
  for (Eigen::Index v = 0; v < n_vertices; ++v)
    if (!used[static_cast<std::size_t>(v)])
      throw TopologyError("vertex " + std::to_string(v) + " belongs to no face; IIC cannot place it");
  default_faces_ = std::make_unique<FaceSystem>(topology_, dual_, default_pattern());
  Pattern refine = default_pattern();
  refine.uniform = kDefaultRefineWeight;
  default_refine_faces_ = std::make_unique<FaceSystem>(topology_, dual_, refine);
  default_vertices_ = std::make_unique<VertexSystem>(topology_, default_pattern());
}

std::vector<TreeStep> IicTopology::spanning_tree(int32_t root) const {
  const Eigen::Index nf = topology_.face_count();
  if (root < 0 || root >= nf) throw InvalidInputError("tree root face out of range");
  std::vector<char> seen(static_cast<std::size_t>(nf), 0);
  std::vector<TreeStep> steps;
  steps.reserve(static_cast<std::size_t>(nf));
  std::vector<int32_t> queue{root};
  seen[static_cast<std::size_t>(root)] = 1;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int32_t f = queue[head];
    for (int k = 0; k < 3; ++k) {
      const int32_t d = dual_of_face_[static_cast<std::size_t>(3 * f + k)];
      if (d < 0) continue;
      const DualEdge& de = dual_[static_cast<std::size_t>(d)];
      const int32_t g = de.R == f ? de.L : de.R;
      if (seen[static_cast<std::size_t>(g)]) continue;
      seen[static_cast<std::size_t>(g)] = 1;
      steps.push_back({g, f, d, g == de.L});
      queue.push_back(g);
    }
  }
  return steps;
}

}  // namespace mnk::iic
