// The two discrete Laplacians whose spectra describe a shape, as pencils K f = lambda diag(m) f
// with K symmetric positive semi-definite (constants span its null space on a connected mesh)
// and m > 0:
//   MDS (thesis eq. 5.10): K = D - W, W_ij = 1 / |e_ij| on edges, m_i = deg(i) (edge count).
//   LB (Meyer et al. 2002): K = D - W, W_ij = (cot alpha_ij + cot beta_ij) / 2, m_i = mixed
//   Voronoi area of vertex i.
#pragma once

#include <Eigen/Core>

#include "linalg/sparse_cholesky.h"  // SparseMatrix
#include "mesh/topology.h"
#include "mesh/tri_mesh.h"

namespace mnk::spectrum {

enum class Kind { MDS, LaplaceBeltrami };

const char* kind_name(Kind kind);

struct Pencil {
  linalg::SparseMatrix K;  // n by n, upper triangle only (with the full diagonal), compressed
  Eigen::VectorXd mass;    // n positive diagonal entries of M
};

// V #V by 3 positions on `topology` (same vertex count). Throws TopologyError when the sizes
// differ; MeshError for a vertex no face uses, a zero-length edge (MDS), a zero-area face (LB),
// a vertex of zero mixed area, or a mesh of several connected components (lambda_2 = 0 then
// and the descriptor is undefined).
Pencil build_pencil(Kind kind, const MatrixX3d& V, const Topology& topology);

// The symmetric sparsity pattern every pencil of `topology` has (upper triangle, diagonal
// included): what a factorization analyses once per topology.
linalg::SparseMatrix pencil_pattern(const Topology& topology);

// Throws MeshError unless the mesh is one connected component with every vertex used.
void require_connected(const Topology& topology);

}  // namespace mnk::spectrum
