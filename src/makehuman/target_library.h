// The MakeHuman body (vertices 0..13379 of base.obj, group "body") and a set of its morph
// targets held as sparse float offsets, read once from the hm08 data folder at run time.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::makehuman {

inline constexpr int64_t kBaseVertexCount = 19158;  // all of base.obj, as the targets index it
inline constexpr int64_t kBodyVertexCount = 13380;  // the body group: vertices 0..13379

class TargetLibrary {
 public:
  // Reads <dir>/base.obj (body group) and <dir>/targets/<name>.target for every name, with
  // `threads` reader threads (>= 1). Offsets of vertices >= vertex_count are dropped: the
  // default keeps the body; kBaseVertexCount keeps base.obj's helper geometry too (the joint
  // cubes that the skeleton's joint regressor learns from). NotFoundError names a missing
  // target file; ParseError/IoError say what is wrong with a file; MeshError when the body
  // group is not the 13,380-vertex body; InvalidInputError for a vertex_count outside
  // [kBodyVertexCount, kBaseVertexCount].
  TargetLibrary(const std::string& makehuman_dir, const std::vector<std::string>& names, int threads = 2,
                int64_t vertex_count = kBodyVertexCount);

  const TriMesh& body() const { return body_; }  // neutral body: V #13380 by 3, decimetres
  // The neutral positions of the first vertex_count() base.obj vertices (the body first),
  // decimetres: what compositions start from.
  const MatrixX3d& base_vertices() const { return base_; }
  int64_t vertex_count() const { return base_.rows(); }
  const std::string& directory() const { return dir_; }

  // The id of a loaded target; NotFoundError when it was not loaded.
  int id(const std::string& name) const;
  bool has(const std::string& name) const { return ids_.count(name) != 0; }
  std::size_t size() const { return targets_.size(); }
  const std::string& name(int id) const { return names_.at(static_cast<std::size_t>(id)); }

  // V += w * delta(id). V is #vertex_count() by 3.
  void add_scaled(int id, double w, MatrixX3d& V) const;

  // Non-zero offsets of a target (for tests and statistics).
  std::size_t nonzeros(int id) const { return targets_.at(static_cast<std::size_t>(id)).index.size(); }

 private:
  struct Sparse {
    std::vector<int32_t> index;  // affected body vertices, increasing
    std::vector<float> delta;    // 3 per index
  };
  std::string dir_;
  TriMesh body_;
  MatrixX3d base_;
  std::vector<Sparse> targets_;
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> ids_;
};

}  // namespace mnk::makehuman
