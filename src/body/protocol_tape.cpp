#include "body/protocol_tape.h"

#include <string>

#include "body/joint_points.h"
#include "core/error.h"

namespace mnk::body {

measure::PartLabels part_labels(const skeleton::BodyPartMap& parts) {
  measure::PartLabels out;
  for (int p = 0; p < skeleton::kBodyPartCount; ++p)
    out.names.emplace_back(skeleton::body_part_name(static_cast<skeleton::BodyPart>(p)));
  out.vertex_part.reserve(parts.vertex_part.size());
  for (const auto part : parts.vertex_part) out.vertex_part.push_back(static_cast<int8_t>(part));
  return out;
}

measure::Tape protocol_tape(const Template& t, const skeleton::BodyRig& rig, measure::DensityModel density) {
  if (static_cast<Eigen::Index>(rig.parts.vertex_part.size()) != t.mesh.V.rows())
    throw InvalidInputError("the rig labels " + std::to_string(rig.parts.vertex_part.size()) +
                            " vertices, the template has " + std::to_string(t.mesh.V.rows()));
  return measure::Tape(t.mesh.F, t.mesh.V.rows(), protocol_landmarks(t), measure::protocol_items(), density,
                       part_labels(rig.parts));
}

}  // namespace mnk::body
