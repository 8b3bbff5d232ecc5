// glTF export of bodies through the public C API (manikin/gltf.h), read back with the project's
// reader: buffers, accessors, the skin (163 joints, inverse bind matrices that invert each
// joint's world transform, 4 weights per vertex summing to 1), the landmarks as named nodes,
// the items in extras; and every exported kind passes the Khronos validator.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "gltf/gltf_reader.h"
#include "manikin/manikin.h"
#include "support/test_data.h"
#include "validator.h"

namespace mnk::gltf {
namespace {

std::string out_path(const std::string& name) {
  std::filesystem::create_directories(MANIKIN_GLTF_OUT);
  return std::string(MANIKIN_GLTF_OUT) + "/" + name;
}

struct Handles {
  mnk_template* tmpl = nullptr;
  mnk_poser* poser = nullptr;
  mnk_mesh* rest = nullptr;  // the template body, Y up
  Handles() {
    const std::string shared = mnk::test::shared_dir();
    EXPECT_EQ(mnk_template_load(&tmpl, shared.c_str()), MNK_OK);
    EXPECT_EQ(mnk_poser_new(&poser, shared.c_str()), MNK_OK);
    EXPECT_EQ(mnk_template_mesh(&rest, tmpl, MNK_UP_Y), MNK_OK);
  }
  ~Handles() {
    mnk_mesh_free(rest);
    mnk_poser_free(poser);
    mnk_template_free(tmpl);
  }
};
const Handles& h() {
  static const Handles handles;
  return handles;
}

Eigen::Matrix4d node_local(const nlohmann::json& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.contains("rotation")) {
    const auto& q = node["rotation"];
    m.topLeftCorner<3, 3>() =
        Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>()).toRotationMatrix();
  }
  if (node.contains("translation"))
    for (int c = 0; c < 3; ++c) m(c, 3) = node["translation"][c].get<double>();
  return m;
}

// The checks every skinned body file passes; `d` is the document read back.
void expect_skinned_body(const std::string& path, const double* vertices_mm, std::size_t n_vertices,
                         const double* joint_heads_mm /* per bone, may be NULL */, Document& d) {
  d = read_document(path);
  const auto& j = d.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  EXPECT_EQ(j["buffers"][0]["byteLength"].get<std::size_t>(), d.bin.size());
  const auto& prim = j["meshes"][0]["primitives"][0];
  const auto pos = accessor_values(d, prim["attributes"]["POSITION"]);
  EXPECT_EQ(pos.size(), 3 * n_vertices);
  double worst = 0;
  for (std::size_t i = 0; i < pos.size() && i < 3 * n_vertices; ++i)
    worst = std::max(worst, std::abs(pos[i] * 1000.0 - vertices_mm[i]));
  EXPECT_LT(worst, 1e-3) << "positions (mm) differ from the body's by up to " << worst;
  EXPECT_EQ(accessor_values(d, prim["attributes"]["NORMAL"]).size(), 3 * n_vertices);
  EXPECT_EQ(accessor_values(d, prim["indices"]).size(), 3 * mnk_mesh_face_count(h().rest));
  // Skin: the rig's bones, 4 weights per vertex summing to 1 on joints in range.
  const auto& skin = j["skins"][0];
  const std::size_t bones = mnk_poser_bone_count(h().poser);
  EXPECT_EQ(skin["joints"].size(), bones);
  const auto joints = accessor_values(d, prim["attributes"]["JOINTS_0"]);
  const auto weights = accessor_values(d, prim["attributes"]["WEIGHTS_0"]);
  EXPECT_EQ(joints.size(), 4 * n_vertices);
  EXPECT_EQ(weights.size(), 4 * n_vertices);
  for (std::size_t v = 0; v < n_vertices && 4 * v + 3 < weights.size(); ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += weights[4 * v + k];
      EXPECT_LT(joints[4 * v + k], static_cast<double>(bones));
    }
    ASSERT_NEAR(sum, 1.0, 1e-6) << "vertex " << v;
  }
  // Joints: named as the rig's bones, a hierarchy as the rig's, world transforms that the
  // inverse bind matrices invert, placed at the bones' heads.
  const auto ibm = accessor_values(d, skin["inverseBindMatrices"]);
  EXPECT_EQ(ibm.size(), 16 * bones);
  std::vector<Eigen::Matrix4d> world(bones);
  for (std::size_t b = 0; b < bones; ++b) {
    mnk_bone_info info;
    EXPECT_EQ(mnk_poser_bone(h().poser, b, &info), MNK_OK);
    const auto& node = j["nodes"][skin["joints"][b].get<int>()];
    EXPECT_EQ(node["name"], info.name);
    world[b] = (info.parent >= 0 ? world[static_cast<std::size_t>(info.parent)] : Eigen::Matrix4d::Identity()) *
               node_local(node);
    if (info.parent >= 0) {
      const auto& parent = j["nodes"][skin["joints"][info.parent].get<int>()]["children"];
      EXPECT_NE(std::find(parent.begin(), parent.end(), skin["joints"][b]), parent.end()) << info.name;
    }
    Eigen::Matrix4d inverse_bind;
    for (int c = 0; c < 16; ++c) inverse_bind(c % 4, c / 4) = ibm[16 * b + static_cast<std::size_t>(c)];
    EXPECT_TRUE((world[b] * inverse_bind).isIdentity(1e-5)) << info.name;
    if (joint_heads_mm) {
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(world[b](c, 3) * 1000.0, joint_heads_mm[3 * b + c], 0.01) << info.name;
    }
  }
  // Landmarks: named nodes under "landmarks".
  std::size_t landmarks = 0;
  for (const auto& node : j["nodes"])
    if (node.value("name", "") == "landmarks") landmarks = node["children"].size();
  EXPECT_GT(landmarks, 50u);
  validation::expect_valid_gltf(path);
}

// The heads of the posed bones (joint layout of mnk_posed_body_joints).
std::vector<double> bone_heads(const mnk_posed_body* posed) {
  std::vector<double> J(3 * mnk_poser_joint_count(h().poser)), heads;
  mnk_posed_body_joints(posed, J.data(), J.size(), nullptr);
  for (std::size_t b = 0; b < mnk_poser_bone_count(h().poser); ++b) {
    mnk_bone_info info;
    mnk_poser_bone(h().poser, b, &info);
    heads.insert(heads.end(), &J[3 * static_cast<std::size_t>(info.head)], &J[3 * static_cast<std::size_t>(info.head)] + 3);
  }
  return heads;
}

std::vector<double> vertices(const mnk_mesh* m) {
  std::vector<double> V(3 * mnk_mesh_vertex_count(m));
  mnk_mesh_vertices(m, V.data(), V.size(), nullptr);
  return V;
}

TEST(BodyExport, RestBodyWithSkeletonAndLandmarks) {
  mnk_gltf_options o = MNK_GLTF_OPTIONS_INIT;
  o.poser = h().poser;
  o.tmpl = h().tmpl;
  o.name = "template";
  o.extras_json = R"({"source": "test"})";
  const std::string path = out_path("template-rest.glb");
  ASSERT_EQ(mnk_gltf_write(h().rest, path.c_str(), &o), MNK_OK) << mnk_error_last()->message;
  const auto V = vertices(h().rest);
  Document d;
  expect_skinned_body(path, V.data(), V.size() / 3, nullptr, d);
  EXPECT_EQ(d.json["nodes"][0]["name"], "template");
  EXPECT_EQ(d.json["nodes"][0]["extras"]["source"], "test");
}

TEST(BodyExport, SeatedBodyCarriesItsPosedSkeleton) {
  mnk_pose_options po = MNK_POSE_OPTIONS_INIT;
  po.posture = "seated";
  mnk_posed_body* posed = nullptr;
  ASSERT_EQ(mnk_body_pose(&posed, h().poser, h().rest, &po), MNK_OK);
  mnk_mesh* m = nullptr;
  ASSERT_EQ(mnk_posed_body_mesh(&m, posed), MNK_OK);
  mnk_gltf_options o = MNK_GLTF_OPTIONS_INIT;
  o.posed = posed;
  o.tmpl = h().tmpl;
  for (const char* name : {"template-seated.gltf", "template-seated.glb"}) {
    const std::string path = out_path(name);
    ASSERT_EQ(mnk_gltf_write(nullptr, path.c_str(), &o), MNK_OK) << mnk_error_last()->message;
    const auto V = vertices(m);
    const auto heads = bone_heads(posed);
    Document d;
    expect_skinned_body(path, V.data(), V.size() / 3, heads.data(), d);
    EXPECT_EQ(d.json["nodes"][0]["extras"]["posture"], "seated");
  }
  // The posed body's own mesh is accepted; the rest mesh is not its posed body.
  EXPECT_EQ(mnk_gltf_write(m, out_path("seated-again.glb").c_str(), &o), MNK_OK);
  EXPECT_EQ(mnk_gltf_write(h().rest, out_path("wrong.glb").c_str(), &o), MNK_EINVAL);
  mnk_mesh_free(m);
  mnk_posed_body_free(posed);
}

TEST(BodyExport, SynthesizedBodyHasItsItemsInExtras) {
  mnk_model* model = nullptr;
  ASSERT_EQ(mnk_model_open(&model, MANIKIN_DEFAULT_MODEL, nullptr), MNK_OK) << mnk_error_last()->message;
  mnk_synth* synth = nullptr;
  ASSERT_EQ(mnk_synth_new(&synth, model), MNK_OK);
  mnk_synth_item item = {"stature", 1700.0};
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  req.gender = MNK_GENDER_MALE;
  req.items = &item;
  req.item_count = 1;
  mnk_body* body = nullptr;
  ASSERT_EQ(mnk_synth_generate(&body, synth, &req), MNK_OK);
  mnk_mesh* m = nullptr;
  ASSERT_EQ(mnk_body_mesh(&m, body), MNK_OK);
  mnk_gltf_options o = MNK_GLTF_OPTIONS_INIT;
  o.poser = h().poser;
  o.body = body;  // the model's landmarks (no tmpl)
  const std::string path = out_path("synthesized.glb");
  ASSERT_EQ(mnk_gltf_write(m, path.c_str(), &o), MNK_OK) << mnk_error_last()->message;
  const auto V = vertices(m);
  Document d;
  expect_skinned_body(path, V.data(), V.size() / 3, nullptr, d);
  const auto& extras = d.json["nodes"][0]["extras"];
  EXPECT_EQ(extras["gender"], "male");
  EXPECT_EQ(extras["items"]["stature"]["requested"], 1700.0);
  EXPECT_EQ(extras["items"]["stature"]["unit"], "mm");
  EXPECT_NEAR(extras["items"]["stature"]["achieved"].get<double>(), 1700.0, 5.0);
  mnk_mesh_free(m);
  mnk_body_free(body);
  mnk_synth_free(synth);
  mnk_model_free(model);
}

TEST(BodyExport, ErrorsAreNamed) {
  mnk_gltf_options o = MNK_GLTF_OPTIONS_INIT;
  EXPECT_EQ(mnk_gltf_write(h().rest, out_path("body.fbx").c_str(), &o), MNK_EFORMAT);
  EXPECT_EQ(mnk_gltf_write(nullptr, out_path("none.glb").c_str(), &o), MNK_EINVAL);
  o.extras_json = "[1, 2]";
  EXPECT_EQ(mnk_gltf_write(h().rest, out_path("bad-extras.glb").c_str(), &o), MNK_EINVAL);
  o.extras_json = "{oops";
  EXPECT_EQ(mnk_gltf_write(h().rest, out_path("bad-extras.glb").c_str(), &o), MNK_EINVAL);
  EXPECT_NE(std::string(mnk_error_last()->message).find("extras_json"), std::string::npos);
  o.extras_json = nullptr;
  const double tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const int32_t face[3] = {0, 1, 2};
  mnk_mesh* small = nullptr;
  ASSERT_EQ(mnk_mesh_new(&small, tri, 3, face, 1), MNK_OK);
  EXPECT_EQ(mnk_gltf_write(small, out_path("triangle.glb").c_str(), &o), MNK_OK);  // a mesh alone: any mesh
  o.poser = h().poser;
  EXPECT_EQ(mnk_gltf_write(small, out_path("triangle-skin.glb").c_str(), &o), MNK_ETOPOLOGY);
  o.poser = nullptr;
  o.tmpl = h().tmpl;
  EXPECT_EQ(mnk_gltf_write(small, out_path("triangle-landmarks.glb").c_str(), &o), MNK_ETOPOLOGY);
  mnk_mesh_free(small);
  EXPECT_FALSE(std::filesystem::exists(out_path("body.fbx")));
  mnk_gltf_options bad = MNK_GLTF_OPTIONS_INIT;
  bad.version = 99;
  EXPECT_EQ(mnk_gltf_write(h().rest, out_path("v.glb").c_str(), &bad), MNK_EVERSION);
}

}  // namespace
}  // namespace mnk::gltf
