// The frame system of eq. 4.5: minimize over per-face 3x3 matrices X_f
//   sum over interior edges ||X_L - X_R T_e||_F^2 + sum over soft faces w_f ||X_f - H_f||_F^2,
// with X_f = H_f fixed at hard faces; T_e = relative_rotation(...) of encode.h.
//
// Two solvers for the same least-squares problem:
//  - solve_frames_gauged (the default, fast): its system matrix depends on the angles, but in
//    the gauge X_f = Y_f G_f, with rotations G_f close to the solution, it becomes the fixed
//    scalar face Laplacian (x) I3 plus a small perturbation. G is found by propagating T_e along
//    a spanning tree and then by Gauss-Newton steps of the linearized rotation problem, each one
//    solve with the per-topology factorized face Laplacian; the exact eq. 4.5 system is then
//    solved by conjugate gradients preconditioned with that same factorization. Nothing is
//    factorized per body. The first gauge step visits only the edges off the propagation's
//    tree (the others have no residual yet); the operator gathers each face's at most three
//    neighbours with its blocks stored as single-precision C - I (small in the gauge), and the
//    preconditioner runs in single precision: the CG's vectors and sums stay double.
//  - solve_frames_direct: assembles and factorizes the full 3F x 3F system (the straightforward
//    decoder, reference and fallback).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "iic/iic_topology.h"
#include "linalg/sparse_cholesky.h"

namespace mnk::iic {

// Targets of a frame solve, aligned with the FaceSystem's pattern: hard[i] for pattern.hard[i],
// soft[i] for pattern.soft[i]; uniform (one per face) when pattern.uniform > 0.
struct FrameTargets {
  std::vector<Eigen::Matrix3d> hard, soft;
  const std::vector<Eigen::Matrix3d>* uniform = nullptr;
  // Rotations (one per face) known to be close to the solution, e.g. the current frames in a
  // refinement round: used as the gauge as they are, skipping propagation and gauge steps.
  const std::vector<Eigen::Matrix3d>* gauge = nullptr;
};

struct FrameSolveSettings {
  int gauge_steps = 1;            // Gauss-Newton steps on the gauge before CG
  // CG stops at ||b - A y||_F <= tolerance * ||b||_F. At 1e-5 the decoded vertices of a blend
  // of 10 MakeHuman bodies are within 7.7e-7 of the bounding-box diagonal of the exact
  // least-squares decode (1e-6: 1.9e-7, one CG iteration more); IicDecode tests hold 1e-6.
  double tolerance = 1e-5;
  int max_iterations = 300;
};

// Thread CPU seconds of the gauged solve's stages (what the decode's cost is made of; the
// benchmark prints them): propagation of the gauge, the Gauss-Newton gauge steps, the
// connections (the operator's blocks and right-hand side), the CG with its preconditioner
// solves as a part, and the frames written out.
struct FrameSolveSeconds {
  double propagation = 0, gauge = 0, connections = 0, cg = 0, preconditioner = 0, output = 0;
};

struct FrameSolveStats {
  int gauge_steps = 0;
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = false;
  FrameSolveSeconds cpu;
};

// Memory of the gauged solve (gauge rotations, connections, CG vectors), kept by a decoder so
// that repeated decodes do not allocate.
struct FrameScratch {
  std::vector<Eigen::Matrix3d> gauge;
  std::vector<char> on_tree;  // dual edges of the propagation's spanning tree
  std::vector<float> blocks;  // the operator's off-diagonal blocks minus I, 9 values row-major each
  linalg::RowMatrixXd y, res, dir, Ad, b, steps, steps_solved;
  linalg::SingleRows single;  // the preconditioner's single-precision rows
};

// The unnormalized LS frames into X (one per face). Hard faces get their targets.
void solve_frames_gauged(const IicTopology& topo, const FaceSystem& system, const std::vector<Eigen::Matrix3d>& T,
                         const FrameTargets& targets, const FrameSolveSettings& settings, FrameScratch& scratch,
                         std::vector<Eigen::Matrix3d>& X, FrameSolveStats* stats);

// Keeps the symbolic analysis of the last pattern it saw.
class DirectFrameSolver {
 public:
  std::vector<Eigen::Matrix3d> solve(const IicTopology& topo, const FaceSystem& system,
                                     const std::vector<Eigen::Matrix3d>& T, const FrameTargets& targets);

 private:
  Pattern analysed_;
  bool has_analysis_ = false;
  linalg::SparseCholesky factor_;
};

}  // namespace mnk::iic
