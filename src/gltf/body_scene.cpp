#include "gltf/body_scene.h"

#include "core/error.h"

namespace mnk::gltf {

void add_skeleton(Scene& scene, const pose::Poser& poser, const pose::PosedBody& posed) {
  const skeleton::Rig& rig = poser.rig();
  const skeleton::SkinWeights& weights = poser.body_rig().weights;
  if (static_cast<std::size_t>(scene.V.rows()) != weights.vertex_count())
    throw InvalidInputError("glTF skin: the body has " + std::to_string(scene.V.rows()) + " vertices, the rig's weights " +
                            std::to_string(weights.vertex_count()));
  scene.joints.clear();
  for (std::size_t b = 0; b < rig.bones.size(); ++b) {
    const Eigen::Isometry3d& M = posed.bone_motions[b];
    Joint j;
    j.name = rig.bones[b].name;
    j.parent = rig.bones[b].parent;
    j.position = M * posed.rest.head(rig, static_cast<int>(b));
    j.rotation = Eigen::Quaterniond(M.linear() * posed.rest.frames[b]).normalized();
    scene.joints.push_back(std::move(j));
  }
  std::vector<std::vector<std::pair<int, double>>> w(weights.vertex_count());
  for (std::size_t v = 0; v < weights.vertex_count(); ++v)
    for (const auto* i = weights.begin(v); i != weights.end(v); ++i) w[v].emplace_back(i->bone, i->weight);
  top_influences(w, static_cast<int>(rig.bones.size()), scene.skin_joints, scene.skin_weights);
}

void add_landmarks(Scene& scene, const std::vector<measure::Landmark>& landmarks) {
  for (const auto& l : landmarks) {
    for (const auto& [v, weight] : l.weights)
      if (v < 0 || v >= scene.V.rows())
        throw InvalidInputError("landmark '" + l.id + "' refers to vertex " + std::to_string(v) + " of a body with " +
                                std::to_string(scene.V.rows()));
    scene.landmarks.push_back({l.id, measure::landmark_position(l, scene.V)});
  }
}

}  // namespace mnk::gltf
