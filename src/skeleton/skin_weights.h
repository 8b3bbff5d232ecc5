// Skin weights (default_weights.mhw, CC0): how much each bone moves each body vertex. Stored
// per vertex (compressed rows), normalised to sum 1 on load as MakeHuman does (the file's
// weights are rounded to 3 decimals and sum to 0.954..1.063 per vertex).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "skeleton/rig.h"

namespace mnk::skeleton {

struct Influence {
  int32_t bone;   // index into Rig::bones
  double weight;  // > 0; a vertex's weights sum to 1
};

class SkinWeights {
 public:
  SkinWeights() = default;
  SkinWeights(std::vector<int32_t> offsets, std::vector<Influence> influences);

  std::size_t vertex_count() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  // The influences of vertex v, heaviest first.
  const Influence* begin(std::size_t v) const { return influences_.data() + offsets_[v]; }
  const Influence* end(std::size_t v) const { return influences_.data() + offsets_[v + 1]; }
  std::size_t influence_count(std::size_t v) const { return static_cast<std::size_t>(offsets_[v + 1] - offsets_[v]); }
  // The weight of `bone` on vertex v (0 when it has none).
  double weight(std::size_t v, int bone) const;
  // The bone with the largest weight on v.
  int dominant_bone(std::size_t v) const { return begin(v)->bone; }

 private:
  std::vector<int32_t> offsets_;  // #vertices + 1
  std::vector<Influence> influences_;
};

// Parses the .mhw JSON text for the first `vertex_count` vertices of base.obj (the body: 13,380);
// weights of later (helper) vertices are skipped. Per vertex, the weights are divided by their
// total and those below 1e-4 dropped; a vertex no bone weights goes to the root bone (both as
// MakeHuman does). ParseError for malformed JSON (byte offset) or entries that are not
// [vertex, weight] pairs; InvalidInputError for an unknown bone, a negative or non-finite weight,
// a vertex index < 0 or >= vertex_limit, or a vertex listed twice for one bone.
SkinWeights parse_skin_weights(std::string_view json_text, const std::string& source, const Rig& rig,
                               int64_t vertex_count, int64_t vertex_limit);
SkinWeights read_skin_weights(const std::string& path, const Rig& rig, int64_t vertex_count,
                              int64_t vertex_limit);

}  // namespace mnk::skeleton
