// manikin_joint_regressor_tool [--write] [--per-direction K] [SHARED_DIR]: learns the joint regressor
// from random MakeHuman compositions (regressor_training.h), prints its error on the held-out
// compositions and on the training ones, and prints the table (or, with --write, writes it to
// MANIKIN_SOURCE_DIR/src/skeleton/joint_regressor.txt).
#include <cstdio>
#include <cstring>
#include <string>

#include "io/mesh_io.h"
#include "makehuman/target_library.h"
#include "regressor_training.h"
#include "skeleton/body_rig.h"
#include "support/test_data.h"

int main(int argc, char** argv) {
  bool write = false;
  int support = -1;
  std::string shared = mnk::test::shared_dir();
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--write") == 0) write = true;
    else if (std::strcmp(argv[i], "--per-direction") == 0 && i + 1 < argc) support = std::atoi(argv[++i]);
    else shared = argv[i];
  }
  try {
    using namespace mnk;
    const skeleton::Rig rig = skeleton::read_rig(skeleton::default_rig_path(shared), skeleton::kRigVertexLimit);
    const test::RegressorBodies bodies = test::regressor_bodies(shared);
    skeleton::RegressorTable table;
    if (support > 0) {
      skeleton::RegressorLearning o;
      o.per_direction = support;
      table = skeleton::learn_regressor(rig, bodies.rest, bodies.train, makehuman::kBodyVertexCount, o);
    } else {
      table = test::learn_builtin_table(rig, bodies);
    }
    const skeleton::JointRegressor r(rig, table, makehuman::kBodyVertexCount);
    std::size_t terms = 0;
    for (const auto& [name, t] : table.joints) terms += t.size();
    const auto held = test::regressor_error(rig, r, bodies.test);
    const auto train = test::regressor_error(rig, r, bodies.train);
    const auto rest = test::regressor_error(rig, r, {bodies.rest});
    std::fprintf(stderr,
                 "%zu learned joints, %zu terms (%.1f per joint); error (mm): held-out mean %.3f max %.3f (%s), "
                 "train mean %.3f max %.3f, template %.3f\n",
                 table.joints.size(), terms, double(terms) / double(table.joints.size()), held.mean_mm, held.max_mm,
                 held.worst_joint.c_str(), train.mean_mm, train.max_mm, rest.mean_mm);
    const std::string text = skeleton::format_regressor_table(table, test::regressor_table_header());
    if (write) {
      const std::string path = std::string(MANIKIN_SOURCE_DIR) + "/src/skeleton/joint_regressor.txt";
      io::write_file_bytes(path, text);
      std::fprintf(stderr, "wrote %s\n", path.c_str());
    } else if (support <= 0) {
      std::fputs(text.c_str(), stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manikin_joint_regressor_tool: %s\n", e.what());
    return 1;
  }
  return 0;
}
