#include "skeleton/skin_weights.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/json_object.h"
#include "io/mesh_io.h"

namespace mnk::skeleton {

namespace {
constexpr double kDropBelow = 1e-4;  // MakeHuman drops normalised weights below this
}

SkinWeights::SkinWeights(std::vector<int32_t> offsets, std::vector<Influence> influences)
    : offsets_(std::move(offsets)), influences_(std::move(influences)) {}

double SkinWeights::weight(std::size_t v, int bone) const {
  for (const Influence* i = begin(v); i != end(v); ++i)
    if (i->bone == bone) return i->weight;
  return 0.0;
}

SkinWeights parse_skin_weights(std::string_view json_text, const std::string& source, const Rig& rig,
                               int64_t vertex_count, int64_t vertex_limit) {
  using nlohmann::json;
  const json doc = io::parse_json_object(json_text, source);
  const auto wit = doc.find("weights");
  if (wit == doc.end() || !wit->is_object()) throw ParseError(source + ": missing object \"weights\"");
  if (vertex_count < 0 || vertex_count > vertex_limit)
    throw InvalidInputError(source + ": vertex_count outside [0, vertex_limit]");

  std::vector<std::vector<Influence>> per_vertex(static_cast<std::size_t>(vertex_count));
  for (const auto& [name, list] : wit->items()) {
    const std::string where = source + ": bone '" + name + "'";
    const int bone = rig.find_bone(name);
    if (bone < 0) throw InvalidInputError(where + ": no such bone in the skeleton");
    if (!list.is_array()) throw ParseError(where + ": expected an array of [vertex, weight] pairs");
    std::vector<char> seen;
    for (const json& pair : list) {
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() || !pair[1].is_number())
        throw ParseError(where + ": an entry is not a [vertex, weight] pair");
      const int64_t v = pair[0].get<int64_t>();
      const double w = pair[1].get<double>();
      if (v < 0 || v >= vertex_limit)
        throw InvalidInputError(where + ": vertex " + std::to_string(v) + " is outside [0, " +
                                std::to_string(vertex_limit) + ")");
      if (!std::isfinite(w) || w < 0)
        throw InvalidInputError(where + ": vertex " + std::to_string(v) + " has weight " + pair[1].dump() +
                                " (must be finite and >= 0)");
      if (seen.empty()) seen.assign(static_cast<std::size_t>(vertex_limit), 0);
      if (seen[v]) throw InvalidInputError(where + ": vertex " + std::to_string(v) + " is listed twice");
      seen[v] = 1;
      if (v < vertex_count && w > 0) per_vertex[v].push_back({bone, w});
    }
  }

  const int root = [&] {
    for (std::size_t b = 0; b < rig.bones.size(); ++b)
      if (rig.bones[b].parent < 0) return static_cast<int>(b);
    return 0;
  }();
  std::vector<int32_t> offsets{0};
  std::vector<Influence> all;
  for (auto& list : per_vertex) {
    double total = 0;
    for (const auto& i : list) total += i.weight;
    const std::size_t first = all.size();
    if (total > 0)
      for (const auto& i : list)
        if (i.weight / total >= kDropBelow) all.push_back({i.bone, i.weight / total});
    if (all.size() == first) all.push_back({root, 1.0});
    // Renormalise after dropping, heaviest first (ties by bone index, so the order is fixed).
    double kept = 0;
    for (std::size_t k = first; k < all.size(); ++k) kept += all[k].weight;
    for (std::size_t k = first; k < all.size(); ++k) all[k].weight /= kept;
    std::sort(all.begin() + static_cast<std::ptrdiff_t>(first), all.end(), [](const Influence& a, const Influence& b) {
      return a.weight != b.weight ? a.weight > b.weight : a.bone < b.bone;
    });
    offsets.push_back(static_cast<int32_t>(all.size()));
  }
  return SkinWeights(std::move(offsets), std::move(all));
}

SkinWeights read_skin_weights(const std::string& path, const Rig& rig, int64_t vertex_count, int64_t vertex_limit) {
  return parse_skin_weights(io::read_file_bytes(path), path, rig, vertex_count, vertex_limit);
}

}  // namespace mnk::skeleton
