// The two fixed-pattern SPD systems of IIC decoding, factorized once per constraint pattern:
//  - FaceSystem: the scalar face (dual-graph) Laplacian, one unknown per free face, with the
//    diagonal raised by soft frame weights. It is the exact matrix of the linearized rotation
//    problem and the preconditioner of the frame system (frame_solve.h).
//  - VertexSystem: the matrix of eq. 4.6, the vertex graph Laplacian with each edge weighted by
//    its number of faces, plus soft position weights.
// Hard constraints remove their unknowns. Both are immutable after construction; solves take
// caller-owned memory and so may run from several threads at once.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "linalg/sparse_cholesky.h"
#include "mesh/topology.h"

namespace mnk::iic {

// Which unknowns are fixed (hard) or pulled toward a target (soft weight > 0). `uniform` adds
// the same soft weight to every free unknown (the refinement's pull toward current frames).
struct Pattern {
  std::vector<int32_t> hard;          // sorted, distinct
  std::vector<int32_t> soft;          // sorted, distinct, disjoint from hard
  std::vector<double> soft_weights;   // one per soft entry, > 0
  double uniform = 0.0;
  bool operator==(const Pattern& o) const {
    return hard == o.hard && soft == o.soft && soft_weights == o.soft_weights && uniform == o.uniform;
  }
};

// An interior edge seen from the dual graph: faces R and L (encode.h) and the position k of
// the edge in each face's face_edges.
struct DualEdge {
  int32_t edge, R, L;
  int8_t kR, kL;
};
std::vector<DualEdge> dual_edges(const Topology& topology);

class IndexedSystem {
 public:
  const Pattern& pattern() const { return pattern_; }
  // Unknown index of an element, or -1 when it is hard.
  const std::vector<int32_t>& free_index() const { return free_index_; }
  Eigen::Index unknowns() const { return n_free_; }
  // Soft weight per unknown (0 where none), uniform included.
  const Eigen::VectorXd& soft_weight() const { return soft_weight_; }
  // Solves in the system's unknown order, row-major right-hand sides (one pass for all
  // columns; thread-safe).
  void solve_rows(const linalg::RowMatrixXd& B, linalg::RowMatrixXd& X, linalg::RowMatrixXd& scratch) const {
    rows_.solve(B, X, scratch);
  }
  // Row solves in the factor's order (see LdltRowSolver::solve_permuted_in_place).
  const linalg::LdltRowSolver& row_solver() const { return rows_; }
  // Row of each unknown in the factor's order.
  const std::vector<int32_t>& factor_row() const { return factor_row_; }
  // Row in the factor's order of each element (face or vertex), -1 where it is hard.
  const std::vector<int32_t>& element_row() const { return element_row_; }

 protected:
  // Validates the pattern against n elements and fills the index maps.
  IndexedSystem(Pattern pattern, Eigen::Index n, const char* what);
  void factorize(std::vector<Eigen::Triplet<double>>& triplets);

  Pattern pattern_;
  std::vector<int32_t> free_index_;
  Eigen::Index n_free_ = 0;
  Eigen::VectorXd soft_weight_;
  linalg::SparseCholesky factor_;
  linalg::LdltRowSolver rows_;
  std::vector<int32_t> factor_row_, element_row_;
};

class FaceSystem : public IndexedSystem {
 public:
  FaceSystem(const Topology& topology, const std::vector<DualEdge>& dual, Pattern pattern);
  // Number of dual edges at each free face (its Laplacian degree, hard neighbours included).
  const Eigen::VectorXd& degree() const { return degree_; }
  // Dual edges with both faces free, ordered by their L face's row in the factor's order, so
  // that a sweep over them touches the frame CG's vectors nearly in sequence.
  const std::vector<int32_t>& free_links() const { return free_links_; }
  // The off-diagonal blocks of the frame CG's operator, by row (factor order): row j's blocks
  // are the slots row_link_start()[j] .. row_link_start()[j + 1] - 1, and row_neighbour()[q]
  // is the row that slot q's block multiplies. Free link k (free_links()[k]) has two slots:
  // link_slots()[2k] in its L row (block C_k) and link_slots()[2k + 1] in its R row (C_k^T).
  const std::vector<int32_t>& row_link_start() const { return row_link_start_; }
  const std::vector<int32_t>& row_neighbour() const { return row_neighbour_; }
  const std::vector<int32_t>& link_slots() const { return link_slots_; }
  // Free link of each dual edge (index into free_links()), -1 when a face of it is hard: lets
  // per-body passes walk the dual edges in their own order, which follows the mesh and so
  // reads the per-face and per-edge arrays nearly in sequence.
  const std::vector<int32_t>& link_of_dual() const { return link_of_dual_; }

 private:
  Eigen::VectorXd degree_;
  std::vector<int32_t> free_links_, row_link_start_, row_neighbour_, link_slots_, link_of_dual_;
};

class VertexSystem : public IndexedSystem {
 public:
  VertexSystem(const Topology& topology, Pattern pattern);
};

}  // namespace mnk::iic
