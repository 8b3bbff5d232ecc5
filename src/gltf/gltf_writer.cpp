#include "gltf/gltf_writer.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "io/mesh_io.h"

namespace mnk::gltf {

namespace {

using nlohmann::json;

// glTF's numeric constants (glTF 2.0 spec, 5.1.3 and 5.11).
constexpr int kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125, kFloat = 5126;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

static_assert(sizeof(float) == 4, "glTF needs IEEE float32");

class Layout {
 public:
  explicit Layout(json& doc) : doc_(doc) {
    doc_["bufferViews"] = json::array();
    doc_["accessors"] = json::array();
  }

  // Appends the bytes as a new buffer view (4-byte aligned) and an accessor over it; returns the
  // accessor index.
  template <class T>
  int add(const std::vector<T>& values, int component_type, const char* type, std::size_t count, int target,
          json extra = json::object()) {
    while (bin_.size() % 4) bin_.push_back('\0');
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", values.size() * sizeof(T)}};
    if (target) view["target"] = target;
    const std::size_t at = bin_.size();
    bin_.resize(at + values.size() * sizeof(T));
    if (!values.empty()) std::memcpy(&bin_[at], values.data(), values.size() * sizeof(T));
    doc_["bufferViews"].push_back(view);
    json accessor = {{"bufferView", doc_["bufferViews"].size() - 1}, {"componentType", component_type},
                     {"count", count}, {"type", type}};
    accessor.update(extra);
    doc_["accessors"].push_back(accessor);
    return static_cast<int>(doc_["accessors"].size() - 1);
  }

  std::string take() {
    while (bin_.size() % 4) bin_.push_back('\0');
    return std::move(bin_);
  }

 private:
  json& doc_;
  std::string bin_;
};

// Float32 values of a #rows by 3 matrix times `scale`, and their per-column min / max (what the
// file holds, so that the accessor's bounds match its data exactly).
std::vector<float> to_float3(const MatrixX3d& M, double scale, json& min, json& max) {
  std::vector<float> out(static_cast<std::size_t>(M.size()));
  std::array<float, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<float>::max());
  hi.fill(std::numeric_limits<float>::lowest());
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (int c = 0; c < 3; ++c) {
      const float f = static_cast<float>(M(r, c) * scale);
      out[static_cast<std::size_t>(3 * r + c)] = f;
      lo[c] = std::min(lo[c], f);
      hi[c] = std::max(hi[c], f);
    }
  min = {lo[0], lo[1], lo[2]};
  max = {hi[0], hi[1], hi[2]};
  return out;
}

std::vector<float> unit_normals(const MatrixX3d& N) {
  std::vector<float> out(static_cast<std::size_t>(N.size()));
  for (Eigen::Index r = 0; r < N.rows(); ++r) {
    const Eigen::Vector3f n = N.row(r).transpose().cast<float>().normalized();
    for (int c = 0; c < 3; ++c) out[static_cast<std::size_t>(3 * r + c)] = n[c];
  }
  return out;
}

// Weights renormalized in float32 (the validator checks the float sum), heaviest slot absorbing
// the rounding; unused slots keep joint 0 and weight 0.
std::vector<float> float_weights(const MatrixX4d& W) {
  std::vector<float> out(static_cast<std::size_t>(W.size()));
  for (Eigen::Index v = 0; v < W.rows(); ++v) {
    const double sum = W.row(v).sum();
    float* w = &out[static_cast<std::size_t>(4 * v)];
    int heaviest = 0;
    for (int k = 0; k < 4; ++k) {
      w[k] = static_cast<float>(W(v, k) / sum);
      if (w[k] > w[heaviest]) heaviest = k;
    }
    float rest = 0;
    for (int k = 0; k < 4; ++k)
      if (k != heaviest) rest += w[k];
    w[heaviest] = 1.0f - rest;
  }
  return out;
}

// A node's local transform from its and its parent's world transforms, in metres.
void set_local_transform(json& node, const Joint& joint, const Joint* parent) {
  Eigen::Quaterniond r = joint.rotation;
  Eigen::Vector3d t = joint.position * kMetresPerMillimetre;
  if (parent) {
    const Eigen::Quaterniond inv = parent->rotation.conjugate();
    r = inv * joint.rotation;
    t = inv * ((joint.position - parent->position) * kMetresPerMillimetre);
  }
  r.normalize();
  node["translation"] = {t.x(), t.y(), t.z()};
  if (!r.isApprox(Eigen::Quaterniond::Identity(), 1e-12)) node["rotation"] = {r.x(), r.y(), r.z(), r.w()};
}

// Column-major inverse of the joint's world transform, metres.
void append_inverse_bind(std::vector<float>& out, const Joint& joint) {
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
  world.topLeftCorner<3, 3>() = joint.rotation.toRotationMatrix();
  world.topRightCorner<3, 1>() = joint.position * kMetresPerMillimetre;
  Eigen::Matrix4d inv = Eigen::Matrix4d::Identity();
  inv.topLeftCorner<3, 3>() = world.topLeftCorner<3, 3>().transpose();
  inv.topRightCorner<3, 1>() = -inv.topLeftCorner<3, 3>() * world.topRightCorner<3, 1>();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out.push_back(static_cast<float>(inv(r, c)));
}

bool ends_with_ci(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  return std::equal(suffix.begin(), suffix.end(), s.end() - static_cast<std::ptrdiff_t>(suffix.size()),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

}  // namespace

Encoded encode(const Scene& scene, const std::string& generator) {
  check_scene(scene);
  Encoded e;
  json& doc = e.json;
  doc["asset"] = {{"version", "2.0"}, {"generator", generator}};
  Layout layout(doc);

  json attributes;
  json min, max;
  const std::vector<float> positions = to_float3(scene.V, kMetresPerMillimetre, min, max);
  attributes["POSITION"] = layout.add(positions, kFloat, "VEC3", scene.V.rows(), kArrayBuffer, {{"min", min}, {"max", max}});
  const MatrixX3d normals = scene.normals.rows() ? scene.normals : vertex_normals(scene.V, scene.F);
  attributes["NORMAL"] = layout.add(unit_normals(normals), kFloat, "VEC3", scene.V.rows(), kArrayBuffer);
  int indices = -1;
  const std::size_t index_count = static_cast<std::size_t>(scene.F.size());
  if (scene.V.rows() <= 65535) {
    std::vector<uint16_t> idx(scene.F.data(), scene.F.data() + index_count);
    indices = layout.add(idx, kUnsignedShort, "SCALAR", index_count, kElementArrayBuffer);
  } else {
    std::vector<uint32_t> idx(scene.F.data(), scene.F.data() + index_count);
    indices = layout.add(idx, kUnsignedInt, "SCALAR", index_count, kElementArrayBuffer);
  }

  const bool skinned = !scene.joints.empty();
  int inverse_binds = -1;
  if (skinned) {
    const std::size_t n = static_cast<std::size_t>(scene.skin_joints.size());
    if (scene.joints.size() <= 256) {
      std::vector<uint8_t> j(scene.skin_joints.data(), scene.skin_joints.data() + n);
      attributes["JOINTS_0"] = layout.add(j, kUnsignedByte, "VEC4", scene.V.rows(), kArrayBuffer);
    } else {
      std::vector<uint16_t> j(scene.skin_joints.data(), scene.skin_joints.data() + n);
      attributes["JOINTS_0"] = layout.add(j, kUnsignedShort, "VEC4", scene.V.rows(), kArrayBuffer);
    }
    attributes["WEIGHTS_0"] = layout.add(float_weights(scene.skin_weights), kFloat, "VEC4", scene.V.rows(), kArrayBuffer);
    std::vector<float> ibm;
    for (const Joint& j : scene.joints) append_inverse_bind(ibm, j);
    inverse_binds = layout.add(ibm, kFloat, "MAT4", scene.joints.size(), 0);
  }

  doc["materials"] = json::array({{{"name", "skin"},
                                   {"pbrMetallicRoughness",
                                    {{"baseColorFactor", {0.80, 0.62, 0.52, 1.0}}, {"metallicFactor", 0.0},
                                     {"roughnessFactor", 0.8}}}}});
  doc["meshes"] = json::array(
      {{{"name", scene.name}, {"primitives", json::array({{{"attributes", attributes}, {"indices", indices},
                                                           {"material", 0}, {"mode", 4}}})}}});

  // Nodes: 0 the body (mesh, skin, extras); then the joints; then "landmarks" and its children.
  json nodes = json::array();
  json body = {{"name", scene.name}, {"mesh", 0}};
  if (!scene.extras.empty()) body["extras"] = scene.extras;
  if (skinned) body["skin"] = 0;
  nodes.push_back(body);
  json scene_nodes = json::array({0});
  const int first_joint = 1;
  json joint_nodes = json::array();
  for (std::size_t j = 0; j < scene.joints.size(); ++j) {
    const Joint& joint = scene.joints[j];
    json node = {{"name", joint.name}};
    set_local_transform(node, joint, joint.parent >= 0 ? &scene.joints[static_cast<std::size_t>(joint.parent)] : nullptr);
    nodes.push_back(node);
    joint_nodes.push_back(first_joint + static_cast<int>(j));
    if (joint.parent < 0) scene_nodes.push_back(first_joint + static_cast<int>(j));
    else nodes[static_cast<std::size_t>(first_joint + joint.parent)]["children"].push_back(first_joint + static_cast<int>(j));
  }
  if (skinned) {
    json skin = {{"name", "skeleton"}, {"joints", joint_nodes}, {"inverseBindMatrices", inverse_binds}};
    // One root: name it as the skeleton's root (several roots leave `skeleton` out).
    int roots = 0;
    for (const Joint& j : scene.joints) roots += j.parent < 0;
    if (roots == 1) skin["skeleton"] = first_joint;
    doc["skins"] = json::array({skin});
  }
  if (!scene.landmarks.empty()) {
    const int group = static_cast<int>(nodes.size());
    nodes.push_back({{"name", "landmarks"}, {"children", json::array()}});
    for (const Landmark& l : scene.landmarks) {
      const Eigen::Vector3d t = l.position * kMetresPerMillimetre;
      nodes[static_cast<std::size_t>(group)]["children"].push_back(nodes.size());
      nodes.push_back({{"name", l.name}, {"translation", {t.x(), t.y(), t.z()}}});
    }
    scene_nodes.push_back(group);
  }
  doc["nodes"] = nodes;
  doc["scenes"] = json::array({{{"name", scene.name}, {"nodes", scene_nodes}}});
  doc["scene"] = 0;
  e.bin = layout.take();
  doc["buffers"] = json::array({{{"byteLength", e.bin.size()}}});
  return e;
}

std::string format_glb(const Encoded& encoded) {
  std::string text = encoded.json.dump();
  while (text.size() % 4) text.push_back(' ');
  auto u32 = [](std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const uint64_t total = 12 + 8 + text.size() + 8 + encoded.bin.size();
  if (total > UINT32_MAX) throw InvalidInputError("the scene is larger than a .glb can hold (4 GiB)");
  std::string out;
  out.reserve(static_cast<std::size_t>(total));
  u32(out, 0x46546C67);  // "glTF"
  u32(out, 2);
  u32(out, static_cast<uint32_t>(total));
  u32(out, static_cast<uint32_t>(text.size()));
  u32(out, 0x4E4F534A);  // "JSON"
  out += text;
  u32(out, static_cast<uint32_t>(encoded.bin.size()));
  u32(out, 0x004E4942);  // "BIN\0"
  out += encoded.bin;
  return out;
}

void write_gltf(const Scene& scene, const std::string& path, const std::string& generator) {
  if (ends_with_ci(path, ".glb")) {
    io::write_file_bytes(path, format_glb(encode(scene, generator)));
  } else if (ends_with_ci(path, ".gltf")) {
    Encoded e = encode(scene, generator);
    const std::string bin_path = path.substr(0, path.size() - 5) + ".bin";
    const auto slash = bin_path.find_last_of('/');
    e.json["buffers"][0]["uri"] = slash == std::string::npos ? bin_path : bin_path.substr(slash + 1);
    io::write_file_bytes(bin_path, e.bin);
    io::write_file_bytes(path, e.json.dump(1) + "\n");
  } else {
    throw FormatError("'" + path + "': glTF files end in .glb or .gltf");
  }
}

}  // namespace mnk::gltf
