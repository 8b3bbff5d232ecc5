#include "makehuman/body_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "core/error.h"
#include "io/target_format.h"
#include "support/test_data.h"

namespace mnk::makehuman {
namespace {

std::string hm08() { return test::shared_dir() + "/data/makehuman-hm08"; }

const BodyModel& model() {
  static const BodyModel m(hm08(), fitting_modifiers());
  return m;
}

// Adds w times a target file's offsets to V, straight from the file.
void apply_by_hand(const std::string& name, double w, MatrixX3d& V) {
  const auto t = io::read_target(hm08() + "/targets/" + name + ".target", kBaseVertexCount);
  for (std::size_t k = 0; k < t.index.size(); ++k)
    if (t.index[k] < kBodyVertexCount) V.row(t.index[k]) += w * t.delta.row(static_cast<Eigen::Index>(k));
}

TEST(BodyModel, NeutralBodyIsTheBaseBody) {
  const auto& V = model().neutral().V;
  ASSERT_EQ(V.rows(), kBodyVertexCount);
  const double height_cm = (V.col(1).maxCoeff() - V.col(1).minCoeff()) * 10.0;
  EXPECT_NEAR(height_cm, 166.6, 0.5);  // the doc's neutral height
}

TEST(BodyModel, CompositionEqualsTargetsAppliedByHand) {
  BodyParams p;
  p.macro.gender = 1.0;
  p.macro.age = 0.5;
  p.macro.african = p.macro.asian = 0.0;
  p.macro.caucasian = 1.0;
  p.macro.height = 0.75;  // maxheight with weight 0.5
  p.local.assign(model().local_count(), 0.0);
  const std::size_t waist = model().modifier_index("measure-waist-circ");
  const std::size_t foot = model().modifier_index("foot-scale-depth");
  p.local[waist] = -0.4;
  p.local[foot] = 0.7;
  const MatrixX3d V = model().compose(p);

  MatrixX3d expected = model().neutral().V;
  apply_by_hand("macrodetails/caucasian-male-young", 1.0, expected);
  apply_by_hand("macrodetails/universal-male-young-averagemuscle-averageweight", 1.0, expected);
  apply_by_hand("macrodetails/height/male-young-averagemuscle-averageweight-maxheight", 0.5, expected);
  apply_by_hand("measure/measure-waist-circ-decr", 0.4, expected);
  apply_by_hand("armslegs/l-foot-scale-depth-incr", 0.7, expected);
  apply_by_hand("armslegs/r-foot-scale-depth-incr", 0.7, expected);
  // Offsets are stored as float: 1e-6 dm = 0.1 micrometre.
  EXPECT_LT((V - expected).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT((V - model().neutral().V).cwiseAbs().maxCoeff(), 0.1);  // it did change the body
}

TEST(BodyModel, TallerSliderMakesATallerBody) {
  BodyParams p;
  p.local.assign(model().local_count(), 0.0);
  auto height = [&](double h) {
    p.macro.height = h;
    const MatrixX3d V = model().compose(p);
    return V.col(1).maxCoeff() - V.col(1).minCoeff();
  };
  EXPECT_LT(height(0.0), height(0.5));
  EXPECT_LT(height(0.5), height(1.0));
}

TEST(BodyModel, BadSlidersAreRangeErrors) {
  BodyParams p;
  p.local.assign(model().local_count(), 0.0);
  p.local[0] = 1.5;
  EXPECT_THROW(model().compose(p), RangeError);
  p.local.assign(3, 0.0);
  EXPECT_THROW(model().compose(p), RangeError);
  p.local.assign(model().local_count(), 0.0);
  p.macro.age = 0.05;  // a baby: those targets are not loaded
  EXPECT_THROW(model().compose(p), NotFoundError);
}

class TempDir {
 public:
  TempDir() : path_(std::filesystem::temp_directory_path() / ("mnk_mh_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_ / "targets" / "measure");
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

TEST(TargetLibrary, MissingDataGivesClearErrors) {
  try {
    TargetLibrary lib("/nonexistent/makehuman", {});
    FAIL() << "no error";
  } catch (const NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/makehuman/base.obj"), std::string::npos) << e.what();
  }
  TempDir dir;
  std::filesystem::create_symlink(hm08() + "/base.obj", dir.path() / "base.obj");
  try {
    TargetLibrary lib(dir.path().string(), {"measure/absent"});
    FAIL() << "no error";
  } catch (const NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("measure/absent.target"), std::string::npos) << e.what();
  }
}

TEST(TargetLibrary, MalformedTargetIsAParseErrorWithTheLine) {
  TempDir dir;
  std::filesystem::create_symlink(hm08() + "/base.obj", dir.path() / "base.obj");
  std::ofstream(dir.path() / "targets/measure/bad.target") << "# header\n12 0.1 0.2 0.3\n13 0.1 zz 0.3\n";
  try {
    TargetLibrary lib(dir.path().string(), {"measure/bad"}, 1);
    FAIL() << "no error";
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.target:3"), std::string::npos) << e.what();
  }
}

TEST(TargetLibrary, DropsOffsetsOutsideTheBody) {
  TempDir dir;
  std::filesystem::create_symlink(hm08() + "/base.obj", dir.path() / "base.obj");
  std::ofstream(dir.path() / "targets/measure/t.target") << "5 1 0 0\n13379 0 1 0\n13380 0 0 1\n19000 1 1 1\n";
  TargetLibrary lib(dir.path().string(), {"measure/t"}, 1);
  EXPECT_EQ(lib.nonzeros(lib.id("measure/t")), 2u);
  MatrixX3d V = MatrixX3d::Zero(kBodyVertexCount, 3);
  lib.add_scaled(lib.id("measure/t"), 2.0, V);
  EXPECT_DOUBLE_EQ(V(5, 0), 2.0);
  EXPECT_DOUBLE_EQ(V(13379, 1), 2.0);
  EXPECT_DOUBLE_EQ(V.cwiseAbs().sum(), 4.0);
  EXPECT_THROW(lib.id("measure/other"), NotFoundError);
}

}  // namespace
}  // namespace mnk::makehuman
