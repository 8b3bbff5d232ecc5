#include "skeleton/skin_weights.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "body/template.h"
#include "skeleton/body_rig.h"
#include "support/test_data.h"

namespace mnk::skeleton {
namespace {

TEST(SkinWeights, EveryBodyVertexIsWeightedAndNormalised) {
  const BodyRig r = load_body_rig(test::shared_dir());
  ASSERT_EQ(r.weights.vertex_count(), static_cast<std::size_t>(kRigBodyVertices));
  std::size_t most = 0;
  for (std::size_t v = 0; v < r.weights.vertex_count(); ++v) {
    double s = 0, prev = 2;
    for (const Influence* i = r.weights.begin(v); i != r.weights.end(v); ++i) {
      EXPECT_GT(i->weight, 0);
      EXPECT_LE(i->weight, prev);  // heaviest first
      prev = i->weight;
      s += i->weight;
    }
    EXPECT_NEAR(s, 1.0, 1e-12) << "vertex " << v;
    most = std::max(most, r.weights.influence_count(v));
  }
  EXPECT_EQ(most, 9u);  // SOURCE.txt: up to 9 influences per body vertex
}

TEST(SkinWeights, NormalisationDividesByTheFileTotal) {
  const Rig rig = parse_rig(R"({"bones": {"a": {"head": "h", "tail": "t", "parent": null},
      "b": {"head": "t", "tail": "u", "parent": "a"}}, "joints": {"h": [0], "t": [1], "u": [2]}})",
                            "t", 10);
  const SkinWeights w = parse_skin_weights(R"({"weights": {"a": [[0, 0.3], [1, 0.5]], "b": [[0, 0.9], [5, 1]]}})",
                                           "t.mhw", rig, 3, 10);
  ASSERT_EQ(w.vertex_count(), 3u);
  EXPECT_NEAR(w.weight(0, 0), 0.25, 1e-15);
  EXPECT_NEAR(w.weight(0, 1), 0.75, 1e-15);
  EXPECT_EQ(w.dominant_bone(0), 1);
  EXPECT_EQ(w.weight(1, 0), 1.0);
  // vertex 2 has no weight: it goes to the root bone, as MakeHuman does
  EXPECT_EQ(w.dominant_bone(2), 0);
  EXPECT_EQ(w.weight(2, 0), 1.0);
}

TEST(SkinWeights, MalformedFilesGivePreciseErrors) {
  const Rig rig = parse_rig(R"({"bones": {"a": {"head": "h", "tail": "t", "parent": null}},
      "joints": {"h": [0], "t": [1]}})", "t", 10);
  auto code_and_text = [&](const std::string& text, int code, const std::string& fragment) {
    try {
      parse_skin_weights(text, "t.mhw", rig, 3, 10);
      ADD_FAILURE() << "no error for " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), code) << e.what();
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  code_and_text("{\"weights\": ", MNK_EPARSE, "t.mhw: byte ");
  code_and_text("{}", MNK_EPARSE, "missing object \"weights\"");
  code_and_text(R"({"weights": {"zz": []}})", MNK_EINVAL, "bone 'zz': no such bone");
  code_and_text(R"({"weights": {"a": [[0]]}})", MNK_EPARSE, "bone 'a': an entry is not a [vertex, weight] pair");
  code_and_text(R"({"weights": {"a": [[10, 1]]}})", MNK_EINVAL, "vertex 10 is outside [0, 10)");
  code_and_text(R"({"weights": {"a": [[1, -0.5]]}})", MNK_EINVAL, "vertex 1 has weight -0.5");
  code_and_text(R"({"weights": {"a": [[1, 0.5], [1, 0.5]]}})", MNK_EINVAL, "vertex 1 is listed twice");
}

TEST(BodyParts, LimbVerticesFallOnTheirSideAndBothThighsAreSeparate) {
  const BodyRig r = load_body_rig(test::shared_dir());
  const body::Template t = body::load_template_geometry(test::shared_dir());
  std::array<int, kBodyPartCount> count{};
  for (std::size_t v = 0; v < r.parts.vertex_part.size(); ++v) {
    const BodyPart p = r.parts.vertex_part[v];
    ++count[static_cast<std::size_t>(p)];
    // body frame: +x is the body's left; left parts are the even ones from ShoulderL on
    const int k = static_cast<int>(p);
    if (k >= static_cast<int>(BodyPart::ShoulderL)) {
      const bool left = (k - static_cast<int>(BodyPart::ShoulderL)) % 2 == 0;
      EXPECT_GT(left ? t.mesh.V(v, 0) : -t.mesh.V(v, 0), 0.0) << "vertex " << v << " " << body_part_name(p);
    }
    // mirror-symmetric weights give mirror-symmetric parts
    const BodyPart q = r.parts.vertex_part[t.mirror[v]];
    if (k < static_cast<int>(BodyPart::ShoulderL)) {
      EXPECT_EQ(p, q) << "vertex " << v;
    }
  }
  for (int p = 0; p < kBodyPartCount; ++p)
    EXPECT_GT(count[p], 20) << body_part_name(static_cast<BodyPart>(p));
  EXPECT_EQ(bone_part("upperleg02.R"), BodyPart::ThighR);
  EXPECT_EQ(bone_part("finger3-2.L"), BodyPart::HandL);
  EXPECT_EQ(bone_part("spine03"), BodyPart::Torso);
  EXPECT_EQ(bone_part("jaw"), BodyPart::Head);
  EXPECT_THROW(bone_part("upperarm01"), InvalidInputError);
}

}  // namespace
}  // namespace mnk::skeleton
