#include "iic/vertex_solve.h"

namespace mnk::iic {

MatrixX3d solve_vertices(const Topology& topology, const VertexSystem& sys,
                         const std::vector<Eigen::Matrix3d>& frames,
                         const std::vector<std::array<Eigen::Vector3d, 3>>& local_edges,
                         const PositionTargets& targets) {
  const Pattern& p = sys.pattern();
  // Unknowns are kept in the factor's row order, so that the row solve needs no permuting copies.
  const std::vector<int32_t>& vi = sys.element_row();
  const MatrixX3i& F = topology.faces();
  MatrixX3d V = MatrixX3d::Zero(topology.vertex_count(), 3);
  for (std::size_t h = 0; h < p.hard.size(); ++h) V.row(p.hard[h]) = targets.hard[h].transpose();
  linalg::RowMatrixXd rhs = linalg::RowMatrixXd::Zero(sys.unknowns(), 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Matrix3d& X = frames[static_cast<std::size_t>(f)];
    const auto& le = local_edges[static_cast<std::size_t>(f)];
    for (int k = 0; k < 3; ++k) {
      const int32_t a = F(f, k), b = F(f, (k + 1) % 3);
      const Eigen::RowVector3d d = (X * le[static_cast<std::size_t>(k)]).transpose();
      const int32_t ia = vi[static_cast<std::size_t>(a)], ib = vi[static_cast<std::size_t>(b)];
      // ||v_b - v_a - d||^2: a fixed end moves to the right-hand side.
      if (ib >= 0) rhs.row(ib) += d + (ia < 0 ? Eigen::RowVector3d(V.row(a)) : Eigen::RowVector3d::Zero());
      if (ia >= 0) rhs.row(ia) += -d + (ib < 0 ? Eigen::RowVector3d(V.row(b)) : Eigen::RowVector3d::Zero());
    }
  }
  for (std::size_t s = 0; s < p.soft.size(); ++s)
    rhs.row(vi[static_cast<std::size_t>(p.soft[s])]) += p.soft_weights[s] * targets.soft[s].transpose();
  sys.row_solver().solve_permuted_in_place(rhs);
  for (Eigen::Index v = 0; v < V.rows(); ++v) {
    const int32_t i = vi[static_cast<std::size_t>(v)];
    if (i >= 0) V.row(v) = rhs.row(i);
  }
  return V;
}

}  // namespace mnk::iic
