#include "skeleton/rig.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "skeleton/body_rig.h"
#include "support/test_data.h"

namespace mnk::skeleton {
namespace {

TEST(Rig, DefaultSkeletonHas163BonesWithOneRootAndParentsFirst) {
  const Rig rig = read_rig(default_rig_path(test::shared_dir()), kRigVertexLimit);
  ASSERT_EQ(rig.bones.size(), 163u);
  EXPECT_EQ(rig.joints.size(), 326u);
  int roots = 0;
  for (std::size_t b = 0; b < rig.bones.size(); ++b) {
    if (rig.bones[b].parent < 0) {
      ++roots;
      EXPECT_EQ(rig.bones[b].name, "root");
    } else {
      EXPECT_LT(rig.bones[b].parent, static_cast<int>(b)) << rig.bones[b].name;
    }
    EXPECT_FALSE(rig.bones[b].planes.empty()) << rig.bones[b].name;
  }
  EXPECT_EQ(roots, 1);
  const RigBone& knee = rig.bones[rig.bone("lowerleg01.L")];
  EXPECT_EQ(rig.bones[knee.parent].name, "upperleg02.L");
  EXPECT_EQ(rig.joints[knee.head].name, "lowerleg01.L____head");
}

TEST(Rig, JointsIndexTheBaseMeshAndHelperJointsAreWholeCubes) {
  const Rig rig = read_rig(default_rig_path(test::shared_dir()), kRigVertexLimit);
  int helper = 0, body = 0;
  for (const auto& j : rig.joints) {
    bool all_helper = true, all_body = true;
    for (int32_t v : j.vertices) {
      EXPECT_LT(v, kRigVertexLimit);
      (v >= kRigBodyVertices ? all_body : all_helper) = false;
    }
    EXPECT_TRUE(all_helper || all_body) << j.name << " mixes body and helper vertices";
    helper += all_helper;
    body += all_body;
  }
  EXPECT_EQ(helper, 236);
  EXPECT_EQ(body, 90);
}

TEST(Rig, LookupsByNameThrowNotFoundForUnknownNames) {
  const Rig rig = read_rig(default_rig_path(test::shared_dir()), kRigVertexLimit);
  EXPECT_EQ(rig.find_bone("no-such-bone"), -1);
  EXPECT_THROW(rig.bone("no-such-bone"), NotFoundError);
  EXPECT_THROW(rig.joint("x____head"), NotFoundError);
}

void expect_message(const std::string& text, int code, const std::string& fragment) {
  try {
    parse_rig(text, "t.mhskel", 100);
    ADD_FAILURE() << "no error for " << text;
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

const char* const kGood = R"({"bones": {"a": {"head": "a____head", "tail": "a____tail", "parent": null,
  "rotation_plane": "a____plane"}, "b": {"head": "a____tail", "tail": "b____tail", "parent": "a",
  "rotation_plane": "a____plane"}}, "joints": {"a____head": [0, 1], "a____tail": [2], "b____tail": [3]},
  "planes": {"a____plane": ["a____head", "a____tail", "b____tail"]}})";

TEST(Rig, SmallValidFileParsesWithParentsFirst) {
  const Rig rig = parse_rig(kGood, "t.mhskel", 100);
  ASSERT_EQ(rig.bones.size(), 2u);
  EXPECT_EQ(rig.bones[0].name, "a");
  EXPECT_EQ(rig.bones[1].parent, 0);
  EXPECT_EQ(rig.joints[rig.joint("a____head")].vertices, (std::vector<int32_t>{0, 1}));
}

TEST(Rig, MalformedFilesGivePreciseErrors) {
  expect_message("{\"bones\": {", MNK_EPARSE, "t.mhskel: byte ");
  expect_message("[]", MNK_EPARSE, "top level is not a JSON object");
  expect_message(R"({"bones": {}})", MNK_EPARSE, "missing field \"joints\"");
  std::string s = kGood;
  expect_message(std::string(s).replace(s.find("[0, 1]"), 6, "[0, 100]"), MNK_EINVAL,
                 "joint 'a____head': vertex 100 is outside [0, 100)");
  expect_message(std::string(s).replace(s.find("[0, 1]"), 6, "[0, \"x\"]"), MNK_EPARSE,
                 "joint 'a____head': a vertex index is not an integer");
  expect_message(std::string(s).replace(s.find("\"parent\": \"a\""), 13, "\"parent\": \"c\""), MNK_EINVAL,
                 "bone 'b': parent bone 'c' is not defined");
  expect_message(std::string(s).replace(s.find("\"parent\": null"), 14, "\"parent\": \"b\""), MNK_EINVAL,
                 "no bone is a root");
  expect_message(R"({"bones": {"a": {"head": "h", "tail": "t", "parent": "b"}, "b": {"head": "h", "tail": "t",
      "parent": "a"}, "c": {"head": "h", "tail": "t", "parent": null}}, "joints": {"h": [0], "t": [1]}})",
                 MNK_EINVAL, "the parents of bone 'a' form a cycle");
  expect_message(std::string(s).replace(s.find("\"tail\": \"b____tail\""), 19, "\"tail\": 3"), MNK_EPARSE,
                 "bone 'b': field \"tail\" is not a string");
  expect_message(std::string(s).replace(s.find("\"head\": \"a____head\""), 19, "\"head\": \"zz\""),
                 MNK_EINVAL, "bone 'a': head joint 'zz' is not defined");
}

TEST(Rig, MissingFileIsAnIoError) {
  EXPECT_THROW(read_rig("/nonexistent/default.mhskel", kRigVertexLimit), IoError);
}

}  // namespace
}  // namespace mnk::skeleton
