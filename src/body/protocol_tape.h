// The tape of the protocol table (measure::protocol_items) for the template topology: the
// protocol landmarks and the rig's body part of each vertex, so that girths and breadths take
// only their own parts (the chest girth never an arm, a thigh girth never the other thigh).
#pragma once

#include <memory>

#include "body/template.h"
#include "measure/tape.h"
#include "skeleton/body_rig.h"

namespace mnk::body {

// ANSUR II seats its subjects on a flat, hard surface: the buttocks flatten and the seat surface
// lies above the lowest point of the uncompressed posed flesh. The tape's seat plane is that
// lowest point raised by this much (mm). Calibrated on ANSUR II train people: the held-out biases
// of the four items taken from the seat in docs/tape-validation.md (sitting height +60.7, eye
// height sitting +55.6, thigh clearance +58.7, elbow rest height +51.5 mm on 100 people, seat at
// the lowest point) average +56.6 mm; the floor-based seated items (knee height sitting +1.4,
// popliteal height +3.3) show that the posture itself is not what is off. A constant: whether it
// should grow with the flesh under the pelvis is the next question (docs/measurements.md).
inline constexpr double kAnsurSeatCompression = 56.6;

// The rig's vertex parts as the tape's part labels (names as skeleton::body_part_name).
measure::PartLabels part_labels(const skeleton::BodyPartMap& parts);

// The rig's poser (pose::Poser, dual-quaternion skinning, feet kept on the floor) as the
// tape's MeshPoser: each item is measured on the body posed into its protocol posture; a seated
// posture's seat plane is the posed body's raised by kAnsurSeatCompression.
std::shared_ptr<const measure::MeshPoser> protocol_poser(const skeleton::BodyRig& rig);

// The same, except that every body is posed with the bone rotations each posture gives on
// `reference` (pose::Poser::pose_with_rotations_of): the map whose derivative the posed items'
// gradients are exactly (pose/pose_derivative.h), for checking them against differences.
std::shared_ptr<const measure::MeshPoser> protocol_poser_with_rotations_of(const skeleton::BodyRig& rig,
                                                                           const MatrixX3d& reference);

// InvalidInputError when the rig's vertex count is not the template's. poser: protocol_poser(rig)
// when null.
measure::Tape protocol_tape(const Template& t, const skeleton::BodyRig& rig, measure::DensityModel density = {},
                            std::shared_ptr<const measure::MeshPoser> poser = nullptr);

}  // namespace mnk::body
