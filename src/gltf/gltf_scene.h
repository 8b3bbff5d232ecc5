// What a glTF 2.0 file of a manikin holds: the body mesh (with vertex normals), optionally its
// skeleton as glTF joints with a skin of up to 4 influences per vertex, landmarks as named
// nodes, and free-form data (the body's item values) in `extras`.
//
// Frame: manikin's body frame (mm, Y up, facing +Z, +X the body's left) is glTF's frame (Y up,
// the asset's front facing +Z, +X to its left) except for the unit: the files are in metres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::gltf {

inline constexpr double kMetresPerMillimetre = 0.001;
inline constexpr int kInfluencesPerVertex = 4;  // glTF's JOINTS_0 / WEIGHTS_0 are VEC4

using MatrixX4i = Eigen::Matrix<int32_t, Eigen::Dynamic, 4, Eigen::RowMajor>;
using MatrixX4d = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

struct Joint {
  std::string name;
  int parent = -1;                    // index into Scene::joints, < own index; -1: a root
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world position in the file's pose, mm
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world orientation
};

struct Landmark {
  std::string name;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm
};

struct Scene {
  std::string name = "manikin";
  MatrixX3d V;        // #V by 3, mm
  MatrixX3i F;        // #F by 3, counter-clockwise = outward
  MatrixX3d normals;  // #V by 3 unit normals; empty: area-weighted normals of (V, F)
  // The skeleton, parents first; empty: no skin. The mesh is bound in the pose it is in: the
  // inverse bind matrices invert each joint's world transform above.
  std::vector<Joint> joints;
  MatrixX4i skin_joints;   // #V by 4 joint indices (unused slots: 0)
  MatrixX4d skin_weights;  // #V by 4 weights >= 0 (unused slots: 0); renormalized on writing
  std::vector<Landmark> landmarks;
  nlohmann::json extras = nlohmann::json::object();  // the scene's extras (e.g. item values)
};

// Area-weighted vertex normals of a closed mesh (unit length; a vertex in no face gets +Y).
MatrixX3d vertex_normals(const MatrixX3d& V, const MatrixX3i& F);

// Keeps each vertex's 4 heaviest influences (a joint listed twice counts once, with the sum of
// its weights; zero weights are dropped, so unused slots are joint 0 with weight 0, as glTF
// validators expect) and renormalizes them to sum 1. `weights` lists per
// vertex (joint, weight) pairs; InvalidInputError for a negative or non-finite weight, a joint
// out of [0, joint_count) or a vertex with no positive weight.
void top_influences(const std::vector<std::vector<std::pair<int, double>>>& weights, int joint_count,
                    MatrixX4i& joints, MatrixX4d& top);

// InvalidInputError when the scene is inconsistent (sizes, parents, indices, non-finite values).
void check_scene(const Scene& scene);

}  // namespace mnk::gltf
