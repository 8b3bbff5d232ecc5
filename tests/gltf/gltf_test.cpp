#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/run_program.h"
#include "io/mesh_io.h"
#include "gltf/gltf_reader.h"
#include "gltf/gltf_writer.h"
#include "support/test_data.h"
#include "validator.h"

namespace mnk::gltf {
namespace {

std::string out_path(const std::string& name) {
  std::filesystem::create_directories(MANIKIN_GLTF_OUT);
  return std::string(MANIKIN_GLTF_OUT) + "/" + name;
}

// The Khronos validator's verdict: 0 errors (its report is printed on failure); validator.h
// says when a missing validator skips instead.
void expect_valid(const std::string& path) { validation::expect_valid_gltf(path); }

// A sphere of radius 100 mm skinned to a 3-joint chain along +Y (root at the centre, the second
// joint turned 90 degrees about Z), with weights by height, two landmarks and item extras.
Scene skinned_sphere() {
  Scene s;
  s.name = "sphere";
  const TriMesh m = test::icosphere(2, 100.0);
  s.V = m.V;
  s.V.col(1).array() += 100.0;
  s.F = m.F;
  s.joints.push_back({"root", -1, Eigen::Vector3d(0, 100, 0), Eigen::Quaterniond::Identity()});
  s.joints.push_back({"middle", 0, Eigen::Vector3d(0, 150, 0),
                      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))});
  s.joints.push_back({"top", 1, Eigen::Vector3d(0, 190, 0), Eigen::Quaterniond::Identity()});
  std::vector<std::vector<std::pair<int, double>>> w(static_cast<std::size_t>(s.V.rows()));
  for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
    const double t = s.V(v, 1) / 200.0;  // 0 at the bottom, 1 at the top
    w[static_cast<std::size_t>(v)] = {{0, 1 - t}, {1, 0.5}, {2, t}, {1, 0.01 * t}};  // joint 1 twice
    if (v % 7 == 0) w[static_cast<std::size_t>(v)].push_back({2, 0.3});  // a 5th influence
  }
  top_influences(w, 3, s.skin_joints, s.skin_weights);
  s.landmarks = {{"top", Eigen::Vector3d(0, 200, 0)}, {"front", Eigen::Vector3d(0, 100, 100)}};
  s.extras = {{"gender", "female"}, {"items", {{"stature", {{"value", 1640.0}, {"unit", "mm"}}}}}};
  return s;
}

TEST(GltfScene, TopInfluencesKeepTheFourHeaviestSummingToOne) {
  MatrixX4i j;
  MatrixX4d w;
  top_influences({{{0, 0.1}, {1, 0.4}, {2, 0.2}, {3, 0.05}, {4, 0.25}}, {{2, 3.0}}}, 5, j, w);
  EXPECT_EQ(j.row(0), (Eigen::RowVector4i(1, 4, 2, 0)));
  EXPECT_NEAR(w.row(0).sum(), 1.0, 1e-15);
  EXPECT_NEAR(w(0, 0), 0.4 / 0.95, 1e-15);
  EXPECT_EQ(j.row(1), (Eigen::RowVector4i(2, 0, 0, 0)));
  EXPECT_EQ(w.row(1), (Eigen::RowVector4d(1, 0, 0, 0)));
  EXPECT_THROW(top_influences({{{5, 1.0}}}, 5, j, w), InvalidInputError);
  EXPECT_THROW(top_influences({{{0, -1.0}}}, 5, j, w), InvalidInputError);
  EXPECT_THROW(top_influences({{}}, 5, j, w), InvalidInputError);
}

TEST(GltfScene, NormalsOfASpherePointOutward) {
  const TriMesh m = test::icosphere(2, 1.0);
  const MatrixX3d N = vertex_normals(m.V, m.F);
  for (Eigen::Index v = 0; v < N.rows(); ++v) EXPECT_GT(N.row(v).dot(m.V.row(v).normalized()), 0.99);
}

void expect_round_trip(const std::string& path) {
  const Scene s = skinned_sphere();
  write_gltf(s, path, "manikin test");
  const Document d = read_document(path);
  const auto& j = d.json;
  EXPECT_EQ(j["asset"]["version"], "2.0");
  ASSERT_EQ(j["buffers"].size(), 1u);
  EXPECT_EQ(j["buffers"][0]["byteLength"].get<std::size_t>(), d.bin.size());
  const auto& prim = j["meshes"][0]["primitives"][0];
  // Positions in metres, float32.
  const auto pos = accessor_values(d, prim["attributes"]["POSITION"]);
  ASSERT_EQ(pos.size(), static_cast<std::size_t>(3 * s.V.rows()));
  for (Eigen::Index v = 0; v < s.V.rows(); ++v)
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(pos[3 * v + c], s.V(v, c) / 1000.0, 1e-6);
  const auto& acc = j["accessors"][prim["attributes"]["POSITION"].get<int>()];
  EXPECT_NEAR(acc["max"][1].get<double>(), 0.2, 1e-6);
  // Indices are the faces.
  const auto idx = accessor_values(d, prim["indices"]);
  ASSERT_EQ(idx.size(), static_cast<std::size_t>(s.F.size()));
  for (Eigen::Index i = 0; i < s.F.size(); ++i) ASSERT_EQ(idx[i], s.F.data()[i]);
  // Unit normals.
  const auto nrm = accessor_values(d, prim["attributes"]["NORMAL"]);
  for (std::size_t v = 0; v < nrm.size(); v += 3)
    ASSERT_NEAR(std::sqrt(nrm[v] * nrm[v] + nrm[v + 1] * nrm[v + 1] + nrm[v + 2] * nrm[v + 2]), 1.0, 1e-6);
  // Skin: 4 influences per vertex, summing to 1, joints in range and as the scene had them.
  const auto joints = accessor_values(d, prim["attributes"]["JOINTS_0"]);
  const auto weights = accessor_values(d, prim["attributes"]["WEIGHTS_0"]);
  ASSERT_EQ(joints.size(), static_cast<std::size_t>(4 * s.V.rows()));
  for (Eigen::Index v = 0; v < s.V.rows(); ++v) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += weights[4 * v + k];
      if (s.skin_weights(v, k) > 0) {
        ASSERT_EQ(joints[4 * v + k], s.skin_joints(v, k));
      }
      ASSERT_NEAR(weights[4 * v + k], s.skin_weights(v, k), 1e-6);
    }
    ASSERT_NEAR(sum, 1.0, 1e-6);
  }
  // Skin joints: nodes with the joints' names, a hierarchy, inverse bind matrices that invert
  // each joint's world transform.
  const auto& skin = j["skins"][0];
  ASSERT_EQ(skin["joints"].size(), 3u);
  const auto ibm = accessor_values(d, skin["inverseBindMatrices"]);
  ASSERT_EQ(ibm.size(), 48u);
  Eigen::Matrix4d parent_world = Eigen::Matrix4d::Identity();
  for (int k = 0; k < 3; ++k) {
    const auto& node = j["nodes"][skin["joints"][k].get<int>()];
    EXPECT_EQ(node["name"], s.joints[k].name);
    Eigen::Matrix4d local = Eigen::Matrix4d::Identity();
    if (node.contains("rotation")) {
      const auto& q = node["rotation"];
      local.topLeftCorner<3, 3>() =
          Eigen::Quaterniond(q[3].get<double>(), q[0].get<double>(), q[1].get<double>(), q[2].get<double>()).toRotationMatrix();
    }
    for (int c = 0; c < 3; ++c) local(c, 3) = node["translation"][c].get<double>();
    const Eigen::Matrix4d world = parent_world * local;
    const Eigen::Matrix4d inverse_bind = Eigen::Map<const Eigen::Matrix4d>(
        Eigen::Matrix<double, 16, 1>(Eigen::Map<const Eigen::Matrix<double, 16, 1>>(&ibm[16 * k])).data());
    EXPECT_TRUE((world * inverse_bind).isIdentity(1e-6)) << k;
    EXPECT_NEAR(world(1, 3), s.joints[k].position.y() / 1000.0, 1e-9);
    parent_world = world;
    if (k < 2) {
      EXPECT_EQ(node["children"][0], skin["joints"][k + 1]);
    }
  }
  EXPECT_EQ(j["nodes"][0]["skin"], 0);
  EXPECT_EQ(j["nodes"][0]["mesh"], 0);
  // Landmarks are named nodes under "landmarks"; the items are in the body node's extras.
  bool found = false;
  for (const auto& node : j["nodes"])
    if (node.value("name", "") == "front") {
      found = true;
      EXPECT_NEAR(node["translation"][2].get<double>(), 0.1, 1e-12);
    }
  EXPECT_TRUE(found);
  EXPECT_EQ(j["nodes"][0]["extras"]["items"]["stature"]["value"], 1640.0);
  expect_valid(path);
}

TEST(GltfWriter, GlbReadsBack) { expect_round_trip(out_path("sphere.glb")); }
TEST(GltfWriter, GltfWithBinReadsBack) {
  expect_round_trip(out_path("sphere.gltf"));
  EXPECT_TRUE(std::filesystem::exists(out_path("sphere.bin")));
}

TEST(GltfWriter, UnskinnedLargeMeshUsesUint32Indices) {
  Scene s;
  const TriMesh m = test::icosphere(6, 500.0);  // 40,962 vertices
  s.V.resize(2 * m.V.rows(), 3);
  s.V << m.V, m.V.rowwise() + Eigen::RowVector3d(1200, 0, 0);
  s.F.resize(2 * m.F.rows(), 3);
  s.F << m.F, (m.F.array() + static_cast<int32_t>(m.V.rows())).matrix();
  const std::string path = out_path("large.glb");
  write_gltf(s, path, "manikin test");
  const Document d = read_document(path);
  const auto& prim = d.json["meshes"][0]["primitives"][0];
  EXPECT_EQ(d.json["accessors"][prim["indices"].get<int>()]["componentType"], 5125);
  EXPECT_FALSE(d.json.contains("skins"));
  EXPECT_EQ(accessor_values(d, prim["indices"]).back(), s.F(s.F.rows() - 1, 2));
  expect_valid(path);
}

TEST(GltfWriter, BadScenesAndExtensionsAreRefused) {
  Scene s = skinned_sphere();
  s.joints[1].parent = 2;
  EXPECT_THROW(write_gltf(s, out_path("bad.glb"), "t"), InvalidInputError);
  s = skinned_sphere();
  s.skin_joints(3, 0) = 3;
  EXPECT_THROW(write_gltf(s, out_path("bad.glb"), "t"), InvalidInputError);
  s = skinned_sphere();
  s.V(0, 0) = NAN;
  EXPECT_THROW(write_gltf(s, out_path("bad.glb"), "t"), InvalidInputError);
  EXPECT_THROW(write_gltf(skinned_sphere(), out_path("bad.fbx"), "t"), FormatError);
  EXPECT_FALSE(std::filesystem::exists(out_path("bad.glb")));
}

TEST(GltfReader, MalformedGlbIsAParseError) {
  const std::string path = out_path("truncated.glb.bad");
  std::string bytes = format_glb(encode(skinned_sphere(), "t"));
  bytes.resize(bytes.size() / 2);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  EXPECT_THROW(read_document(path), ParseError);
}

}  // namespace
}  // namespace mnk::gltf
