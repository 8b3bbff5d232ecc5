// The MakeHuman skeleton definition (default.mhskel, CC0, in ../shared/data/makehuman-rig):
// bones with a head and a tail joint, a parent and a rotation plane; each joint is the mean of
// a list of base.obj vertices. The file fixes the topology of the skeleton; where its joints
// are on a particular body comes from that body's surface (joint_regressor.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mnk::skeleton {

struct RigJoint {
  std::string name;               // "<bone>____head" / "<bone>____tail"
  std::vector<int32_t> vertices;  // base.obj vertex indices (0..19157); position = their mean
};

struct RigBone {
  std::string name;                       // e.g. "upperleg01.L" (.L = the body's left, +x)
  int parent = -1;                        // index into Rig::bones, always < own index; -1: root
  int head = -1, tail = -1;               // indices into Rig::joints
  std::vector<std::array<int, 3>> planes; // rotation plane(s), 3 joint indices each
};

struct Rig {
  std::string name;
  std::vector<RigBone> bones;    // parents before children (the file is alphabetical)
  std::vector<RigJoint> joints;  // in file order (alphabetical)

  // Index of a bone / joint by name, or -1.
  int find_bone(std::string_view name) const;
  int find_joint(std::string_view name) const;
  // The same, throwing NotFoundError naming the bone / joint.
  int bone(std::string_view name) const;
  int joint(std::string_view name) const;
};

// Parses the .mhskel JSON text. `source` names it in errors. Every vertex index must be in
// [0, vertex_limit). ParseError for malformed JSON (with the byte offset) or a missing or
// mistyped field (with the bone/joint/plane and field); InvalidInputError for a name that does
// not resolve, a cycle of parents, no root, or an index out of range.
Rig parse_rig(std::string_view json_text, const std::string& source, int64_t vertex_limit);
// Reads the file (IoError when it cannot) and parses it as above.
Rig read_rig(const std::string& path, int64_t vertex_limit);

// ../shared/data/makehuman-rig inside the shared data folder, and its two files.
std::string rig_directory(const std::string& shared_dir);
std::string default_rig_path(const std::string& shared_dir);      // default.mhskel
std::string default_weights_path(const std::string& shared_dir);  // default_weights.mhw

}  // namespace mnk::skeleton
