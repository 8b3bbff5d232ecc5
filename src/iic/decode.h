// IIC decoding (thesis 4.1.2): the face-frame least-squares problem of eq. 4.5, the
// orthonormalization of the frames (QR, Gram-Schmidt or SVD), the vertex least-squares problem
// of eq. 4.6, and the optional edge-length refinement iterations stopped by eq. 4.7. Handles
// (orientational on faces, positional on vertices; soft or hard) turn decoding into the
// deformation of thesis 4.3.2.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "iic/encode.h"
#include "iic/frame_solve.h"
#include "iic/geometry.h"
#include "iic/iic_topology.h"

namespace mnk::iic {

enum class FrameSolver {
  Gauged = 0,  // fixed-Laplacian-preconditioned CG in a rotation gauge (frame_solve.h); default
  Direct = 1,  // assemble and factorize the 3F x 3F system for every decode
};

struct DecodeOptions {
  Orthonormalization orthonormalization = Orthonormalization::QR;
  FrameSolver solver = FrameSolver::Gauged;
  FrameSolveSettings gauged;  // CG tolerance, iteration cap, Gauss-Newton gauge steps
  // When CG does not reach its tolerance, solve directly instead of failing (reported).
  bool direct_fallback = true;
  // Refinement (thesis 4.1.2): at most this many rounds (0: none). Each round takes the
  // current frames as soft targets of weight refine_weight in the frame solve, then solves the
  // vertices again; it stops when e(k) <= refine_epsilon or |e(k) - e(k-1)| <= refine_epsilon,
  // with e(k) the mean relative edge-length error mean_e |l_e - |v_i - v_j|| / l_e (eq. 4.7 on
  // absolute, relative errors). The thesis suggests epsilon in [1e-4, 1e-3].
  int refine_max_iterations = 0;
  double refine_epsilon = 1e-4;
  double refine_weight = IicTopology::kDefaultRefineWeight;
};

// A face's frame (columns a, b, n, a rotation) or a vertex's position. weight > 0 makes a
// soft handle (adds weight * squared Frobenius/Euclidean distance to the least squares); hard
// handles are met exactly.
struct FrameHandle {
  int32_t face = 0;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  bool hard = true;
  double weight = 1.0;
};
struct PositionHandle {
  int32_t vertex = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool hard = true;
  double weight = 1.0;
};

// No frame handles: face 0's frame is fixed to the identity. No position handles: vertex 0 is
// fixed at the origin. So a plain decode is a rigid motion away from the encoded mesh.
struct Handles {
  std::vector<FrameHandle> frames;
  std::vector<PositionHandle> positions;
};

// Thread CPU seconds of a decode's stages: the relative rotations from the angles, the first
// frame solve (split in DecodeReport::frames.cpu), the orthonormalization, the vertex solve,
// the length error, and the refinement rounds together.
struct DecodeSeconds {
  double rotations = 0, frames = 0, orthonormalization = 0, vertices = 0, length_error = 0, refinement = 0;
};

struct DecodeReport {
  FrameSolveStats frames;            // of the first frame solve
  bool used_direct = false;          // the direct solver ran (chosen or as fallback)
  int refine_iterations = 0;
  double length_error = 0.0;         // e(k) of eq. 4.7 (relative) of the result
  Eigen::Index flat_triangles = 0;   // faces whose lengths broke the triangle inequality
  DecodeSeconds cpu;
};

// Handles with the frame of face `face` and the position of vertex `vertex` taken from V:
// decoding with them reproduces an encoded mesh in place instead of up to a rigid motion.
Handles anchors_from(const MatrixX3d& V, const MatrixX3i& F, int32_t face = 0, int32_t vertex = 0);

// Decodes coordinate sets of one topology. Keeps solver state between calls (the patterns and
// factorizations of non-default handle sets, scratch memory), so it is used by one thread at a
// time; several decoders may share one IicTopology.
class Decoder {
 public:
  explicit Decoder(std::shared_ptr<const IicTopology> topology);
  ~Decoder();

  // #V by 3 positions. InvalidInputError for a coordinate set of the wrong size, non-finite
  // values, lengths <= 0, or bad handles; SolverError when the systems cannot be solved.
  MatrixX3d decode(const Coordinates& x, const DecodeOptions& options = {}, const Handles& handles = {},
                   DecodeReport* report = nullptr);

  const IicTopology& topology() const { return *topo_; }

 private:
  struct Cache;
  std::shared_ptr<const IicTopology> topo_;
  std::unique_ptr<Cache> cache_;
};

// Mean relative edge-length error of positions V against the lengths in x (eq. 4.7).
double length_error(const Topology& topology, const Coordinates& x, const MatrixX3d& V);

// Throws InvalidInputError unless x has one finite row per edge with lengths > 0.
void check_coordinates(const Topology& topology, const Coordinates& x);

}  // namespace mnk::iic
