// The bodies the joint regressor is learned and checked on: random MakeHuman compositions
// (macro sliders uniform over adults, every fitting modifier uniform in [-1, 1]) with base.obj's
// helper cubes composed too, so their joint positions are known. Shared by
// manikin_joint_regressor_tool and the tests, so both learn from the same bodies.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"
#include "skeleton/joint_regressor.h"

namespace mnk::test {

struct RegressorBodies {
  MatrixX3d rest;                       // base.obj, all 19,158 vertices, decimetres
  std::vector<MatrixX3d> train, test;   // compositions, same layout
};

inline constexpr int kRegressorTrain = 240;
inline constexpr int kRegressorTest = 100;
inline constexpr uint64_t kRegressorSeed = 20261217;

RegressorBodies regressor_bodies(const std::string& shared_dir, int n_train = kRegressorTrain,
                                 int n_test = kRegressorTest, uint64_t seed = kRegressorSeed,
                                 double local_range = 1.0);

struct RegressorError {
  double mean_mm = 0, max_mm = 0;  // over every helper-defined joint of every body
  std::string worst_joint;
};
// Error of the regressor on bodies (decimetres; reported x 100 in mm).
RegressorError regressor_error(const skeleton::Rig& rig, const skeleton::JointRegressor& r,
                               const std::vector<MatrixX3d>& bodies);

// The learning as the committed table was made.
skeleton::RegressorTable learn_builtin_table(const skeleton::Rig& rig, const RegressorBodies& bodies);

std::string regressor_table_header();

}  // namespace mnk::test
