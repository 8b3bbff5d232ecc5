#include "skeleton/rig.h"

#include <map>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/json_object.h"
#include "io/mesh_io.h"

namespace mnk::skeleton {
namespace {

using nlohmann::json;

const json& field(const json& object, const char* key, const std::string& where) {
  const auto it = object.find(key);
  if (it == object.end()) throw ParseError(where + ": missing field \"" + key + "\"");
  return *it;
}

std::string string_field(const json& object, const char* key, const std::string& where) {
  const json& v = field(object, key, where);
  if (!v.is_string()) throw ParseError(where + ": field \"" + key + "\" is not a string");
  return v.get<std::string>();
}

int resolve(const std::map<std::string, int, std::less<>>& index, const std::string& name,
            const std::string& where, const char* what) {
  const auto it = index.find(name);
  if (it == index.end()) throw InvalidInputError(where + ": " + what + " '" + name + "' is not defined");
  return it->second;
}

// Orders bones so that each parent precedes its children; throws on a cycle.
std::vector<int> parents_first(const std::vector<int>& parent, const std::vector<std::string>& names,
                               const std::string& source) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> order, state(n, 0);  // 0 unseen, 1 on the stack, 2 placed
  for (int start = 0; start < n; ++start) {
    std::vector<int> chain;
    int b = start;
    while (b >= 0 && state[b] == 0) {
      state[b] = 1;
      chain.push_back(b);
      b = parent[b];
    }
    if (b >= 0 && state[b] == 1)
      throw InvalidInputError(source + ": the parents of bone '" + names[b] + "' form a cycle");
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      state[*it] = 2;
      order.push_back(*it);
    }
  }
  return order;
}

}  // namespace

int Rig::find_bone(std::string_view wanted) const {
  for (std::size_t i = 0; i < bones.size(); ++i)
    if (bones[i].name == wanted) return static_cast<int>(i);
  return -1;
}

int Rig::find_joint(std::string_view wanted) const {
  for (std::size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == wanted) return static_cast<int>(i);
  return -1;
}

int Rig::bone(std::string_view wanted) const {
  const int i = find_bone(wanted);
  if (i < 0) throw NotFoundError("the skeleton has no bone '" + std::string(wanted) + "'");
  return i;
}

int Rig::joint(std::string_view wanted) const {
  const int i = find_joint(wanted);
  if (i < 0) throw NotFoundError("the skeleton has no joint '" + std::string(wanted) + "'");
  return i;
}

Rig parse_rig(std::string_view json_text, const std::string& source, int64_t vertex_limit) {
  const json doc = io::parse_json_object(json_text, source);
  Rig rig;
  if (const auto it = doc.find("name"); it != doc.end() && it->is_string()) rig.name = it->get<std::string>();

  // Joints: name -> vertex list.
  const json& joints = field(doc, "joints", source);
  if (!joints.is_object()) throw ParseError(source + ": \"joints\" is not an object");
  std::map<std::string, int, std::less<>> joint_index;
  for (const auto& [name, list] : joints.items()) {
    const std::string where = source + ": joint '" + name + "'";
    if (!list.is_array() || list.empty()) throw ParseError(where + ": expected a non-empty array of vertex indices");
    RigJoint j;
    j.name = name;
    for (const json& v : list) {
      if (!v.is_number_integer()) throw ParseError(where + ": a vertex index is not an integer");
      const int64_t i = v.get<int64_t>();
      if (i < 0 || i >= vertex_limit)
        throw InvalidInputError(where + ": vertex " + std::to_string(i) + " is outside [0, " +
                                std::to_string(vertex_limit) + ")");
      j.vertices.push_back(static_cast<int32_t>(i));
    }
    joint_index.emplace(name, static_cast<int>(rig.joints.size()));
    rig.joints.push_back(std::move(j));
  }

  // Planes: name -> three joint names.
  std::map<std::string, std::array<int, 3>, std::less<>> planes;
  if (const auto it = doc.find("planes"); it != doc.end()) {
    if (!it->is_object()) throw ParseError(source + ": \"planes\" is not an object");
    for (const auto& [name, list] : it->items()) {
      const std::string where = source + ": plane '" + name + "'";
      if (!list.is_array() || list.size() != 3) throw ParseError(where + ": expected three joint names");
      std::array<int, 3> p{};
      for (int k = 0; k < 3; ++k) {
        if (!list[k].is_string()) throw ParseError(where + ": a joint name is not a string");
        p[k] = resolve(joint_index, list[k].get<std::string>(), where, "joint");
      }
      planes.emplace(name, p);
    }
  }

  // Bones, read in file order, then ordered parents first.
  const json& bones = field(doc, "bones", source);
  if (!bones.is_object() || bones.empty()) throw ParseError(source + ": \"bones\" is not a non-empty object");
  std::vector<RigBone> read;
  std::vector<std::string> parent_names;
  std::map<std::string, int, std::less<>> bone_index;
  for (const auto& [name, b] : bones.items()) {
    const std::string where = source + ": bone '" + name + "'";
    if (!b.is_object()) throw ParseError(where + ": not an object");
    RigBone bone;
    bone.name = name;
    bone.head = resolve(joint_index, string_field(b, "head", where), where, "head joint");
    bone.tail = resolve(joint_index, string_field(b, "tail", where), where, "tail joint");
    const json& parent = field(b, "parent", where);
    if (parent.is_null()) parent_names.emplace_back();
    else if (parent.is_string() && !parent.get<std::string>().empty()) parent_names.push_back(parent.get<std::string>());
    else throw ParseError(where + ": field \"parent\" is neither a bone name nor null");
    if (const auto it = b.find("rotation_plane"); it != b.end() && !it->is_null()) {
      std::vector<std::string> names;
      if (it->is_string()) names.push_back(it->get<std::string>());
      else if (it->is_array())
        for (const json& p : *it) {
          if (!p.is_string()) throw ParseError(where + ": a rotation plane name is not a string");
          names.push_back(p.get<std::string>());
        }
      else throw ParseError(where + ": field \"rotation_plane\" is neither a name nor a list of names");
      for (const auto& pn : names) {
        const auto pit = planes.find(pn);
        if (pit == planes.end()) throw InvalidInputError(where + ": rotation plane '" + pn + "' is not defined");
        bone.planes.push_back(pit->second);
      }
    }
    if (bone.head == bone.tail) throw InvalidInputError(where + ": head and tail are the same joint");
    bone_index.emplace(name, static_cast<int>(read.size()));
    read.push_back(std::move(bone));
  }
  std::vector<int> parent(read.size(), -1);
  std::vector<std::string> names;
  int roots = 0;
  for (std::size_t i = 0; i < read.size(); ++i) {
    names.push_back(read[i].name);
    if (parent_names[i].empty()) ++roots;
    else parent[i] = resolve(bone_index, parent_names[i], source + ": bone '" + read[i].name + "'", "parent bone");
  }
  if (roots == 0) throw InvalidInputError(source + ": no bone is a root (every bone has a parent)");
  const std::vector<int> order = parents_first(parent, names, source);
  std::vector<int> new_index(read.size());
  for (std::size_t k = 0; k < order.size(); ++k) new_index[order[k]] = static_cast<int>(k);
  for (int old : order) {
    RigBone b = std::move(read[old]);
    b.parent = parent[old] < 0 ? -1 : new_index[parent[old]];
    rig.bones.push_back(std::move(b));
  }
  return rig;
}

Rig read_rig(const std::string& path, int64_t vertex_limit) {
  return parse_rig(io::read_file_bytes(path), path, vertex_limit);
}

std::string rig_directory(const std::string& shared_dir) { return shared_dir + "/data/makehuman-rig"; }
std::string default_rig_path(const std::string& shared_dir) { return rig_directory(shared_dir) + "/default.mhskel"; }
std::string default_weights_path(const std::string& shared_dir) {
  return rig_directory(shared_dir) + "/default_weights.mhw";
}

}  // namespace mnk::skeleton
