// The space the adjustment deforms a body in: smooth displacement fields built from the
// low-frequency Laplace-Beltrami eigenfunctions of a reference body (manifold harmonics).
// A coefficient vector c gives the displacement D(c) = sum_j c_j mode_j, where each mode moves
// one coordinate axis by one eigenfunction, scaled to 1 mm root-mean-square over the vertices.
//
// Why this space (docs/adjustment.md has the measurements): the eigenfunctions are intrinsic
// (a mode on the thigh does not leak onto the touching other thigh or the arm resting on the
// torso, as an ambient-space RBF would), ordered by smoothness, orthogonal (so the problem is
// well conditioned), and the membrane / thin-plate energy of a displacement is diagonal in
// them: E(c) = sum_j weight_j c_j^2 with weight_j = (lambda_j / lambda_1)^order.
//
// Contacts: where the body touches itself (toes, lips, eyelids, nostrils) the Laplacian gets a
// stiff spring between the facing vertices, so that every eigenfunction, and every change,
// moves both sides of a contact alike instead of pushing one through the other.
//
// Symmetry: on a left/right symmetric reference with a mirror map every eigenfunction is even
// or odd under the mirror (after projection, which removes the template's rounding asymmetry).
// A symmetric displacement moves x by odd functions and y, z by even ones; the asymmetric
// space adds the other three combinations.
//
// Thread-safety: immutable after construction.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "measure/gradient.h"
#include "mesh/tri_mesh.h"

namespace mnk::adjust {

// Row-major: a vertex's values of every mode lie together, for projecting sparse gradients.
using ModeMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct BasisOptions {
  int eigenfunctions = 120;  // nontrivial eigenfunctions computed (modes: ~1.5x this when symmetric)
  bool symmetric = true;     // false: every axis by every eigenfunction (3x)
  int energy_order = 1;      // 1: membrane (Dirichlet) energy, 2: thin-plate (bi-Laplacian)
  // Contacts (contacts.h) within this distance (mm) are glued: 0 glues nothing.
  double contact_radius = 6.0;
  // Weight of a glue spring, relative to the Laplacian's own (cotangent) edge weights, which
  // are of order 1: large enough that glued vertices move within a few per cent of each other.
  double glue_weight = 10.0;
};

// Bounds of the knobs, checked by the constructor.
constexpr int kMinEigenfunctions = 4;
constexpr int kMaxEigenfunctions = 600;

class DeformationBasis {
 public:
  // reference: the body (template topology) whose eigenfunctions span the space. mirror: #V
  // mirror map (mirror[v] = v's counterpart), required when options.symmetric (InvalidInputError
  // otherwise). Throws the errors of the spectrum (MeshError for a mesh without one,
  // ConvergenceError) and RangeError for knobs out of their bounds.
  DeformationBasis(const TriMesh& reference, const std::vector<int32_t>& mirror, const BasisOptions& options);

  Eigen::Index vertex_count() const { return functions_[1].rows(); }
  Eigen::Index mode_count() const { return static_cast<Eigen::Index>(axis_.size()); }
  const BasisOptions& options() const { return options_; }

  // Mode j moves axis(j) (0 x, 1 y, 2 z); its energy weight is weights()[j], its eigenvalue
  // (of the reference's cotangent Laplacian, area-normalized) eigenvalues()[j].
  int axis(Eigen::Index j) const { return axis_[static_cast<std::size_t>(j)]; }
  const Eigen::VectorXd& weights() const { return weights_; }
  const Eigen::VectorXd& eigenvalues() const { return eigenvalues_; }
  std::size_t glued_pairs() const { return glued_; }
  // Modes are ordered axis by axis: those of axis a are [first_mode(a), first_mode(a + 1)).
  Eigen::Index first_mode(int a) const { return first_[a]; }
  // #V by (modes of axis a): the RMS-1 eigenfunctions that move axis a.
  const ModeMatrix& functions(int a) const { return functions_[a]; }

  // D(c): #V by 3 displacement of coefficient vector c (mode_count entries).
  MatrixX3d displacement(const Eigen::VectorXd& c) const;
  // Row-vector times basis: for a #V by 3 field G (e.g. a measurement's vertex gradient), the
  // mode_count vector g_j = <G, mode_j> (the derivative along each mode).
  Eigen::VectorXd project(const MatrixX3d& G) const;
  // The same for a sparse gradient (a tape item's): the cost is its number of vertices.
  Eigen::VectorXd project(const measure::VertexGradient& g) const;
  // Energy c^T W c.
  double energy(const Eigen::VectorXd& c) const;

 private:
  BasisOptions options_;
  ModeMatrix functions_[3];
  Eigen::Index first_[4] = {0, 0, 0, 0};
  std::vector<int> axis_;
  Eigen::VectorXd weights_, eigenvalues_;
  std::size_t glued_ = 0;
};

}  // namespace mnk::adjust
