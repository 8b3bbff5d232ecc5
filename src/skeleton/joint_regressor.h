// Joint positions from the body surface alone: each joint of the rig is a fixed convex
// combination of a few body vertices (weights >= 0, summing to 1, so the joints move with any
// translation of the body and stay inside the flesh around them). Joints the rig already
// defines on body vertices keep that definition (the mean of its vertices); joints defined on
// base.obj's helper cubes, which a fitted, synthesized or scanned body does not have, use
// weights learned from MakeHuman compositions where the cubes are known
// (src/skeleton/joint_regressor.txt, written by manikin_joint_regressor_tool and checked
// against the learning by tests/skeleton).
#pragma once

#include <Eigen/SparseCore>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "mesh/tri_mesh.h"
#include "skeleton/rig.h"

namespace mnk::skeleton {

using JointTerms = std::vector<std::pair<int32_t, double>>;  // (body vertex, weight)

// The learned part, keyed by joint name: the table's text format is '#' comments, then lines
// "joint vertex weight". A joint whose vertex list equals an earlier joint's (the same cube) is
// stored once, under the first such joint in rig order.
struct RegressorTable {
  std::vector<std::pair<std::string, JointTerms>> joints;
};
// ParseError (with the line) on a malformed line.
RegressorTable parse_regressor_table(std::string_view text, std::string_view name);
std::string format_regressor_table(const RegressorTable& table, std::string_view header_comment);

// The first joint (in rig order) with the same vertex list as `joint`: the table key.
int canonical_joint(const Rig& rig, int joint);
// True when the joint is defined on helper vertices (>= body_vertices), so needs the table.
bool needs_regression(const Rig& rig, int joint, int64_t body_vertices);

class JointRegressor {
 public:
  // One row per rig joint. InvalidInputError when the table misses a joint that needs it, names
  // an unknown joint or a vertex outside [0, body_vertices), or its weights are negative or do
  // not sum to 1 within 1e-4 (they are then scaled to sum exactly 1).
  JointRegressor(const Rig& rig, const RegressorTable& table, int64_t body_vertices);

  std::size_t joint_count() const { return terms_.size(); }
  int64_t vertex_count() const { return vertex_count_; }
  const JointTerms& terms(int joint) const { return terms_.at(static_cast<std::size_t>(joint)); }
  // #joints by vertex_count(): joints = matrix() * V (linear in the body's vertices).
  const Eigen::SparseMatrix<double, Eigen::RowMajor>& matrix() const { return matrix_; }
  // Joint positions (#joints by 3) of a body V (#vertex_count() by 3, any units and frame).
  // InvalidInputError when V has another number of rows.
  MatrixX3d joints(const MatrixX3d& V) const;

 private:
  int64_t vertex_count_;
  std::vector<JointTerms> terms_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> matrix_;
};

// The table compiled into the library (src/skeleton/joint_regressor.txt).
std::string_view builtin_regressor_text();

struct RegressorLearning {
  int per_direction = 4;    // support: nearest body vertices per each of 26 directions from the joint
  double ridge = 1e-4;      // Tikhonov weight, relative to the mean squared vertex-joint distance
  double drop_below = 1e-4; // weights below this are dropped and the rest rescaled to sum 1
  double rest_weight = 0.1; // the rest body (the template) counts as this share of the samples
};

// Learns the table from bodies whose helper cubes are known: `rest` and every sample are
// #vertex_limit by 3 (body vertices first, then base.obj's helpers). Per joint needing
// regression: minimise sum over samples |sum_i w_i x_i - joint|^2 + ridge |w|^2 over w >= 0,
// sum w = 1, on the body vertices around the joint on `rest` (per_direction per direction);
// `rest` itself is one more sample of weight rest_weight * #samples.
RegressorTable learn_regressor(const Rig& rig, const MatrixX3d& rest, const std::vector<MatrixX3d>& samples,
                               int64_t body_vertices, const RegressorLearning& options = {});

// The joint positions the rig defines on a full base.obj-topology vertex set (#vertex_limit by
// 3): the mean of each joint's vertices. The ground truth the regressor is learned from.
MatrixX3d rig_joints(const Rig& rig, const MatrixX3d& V_full);

}  // namespace mnk::skeleton
