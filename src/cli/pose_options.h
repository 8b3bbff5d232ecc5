// The posing options shared by `manikin pose` and `manikin generate` (and the families):
// --posture NAME, --joint BONE=RX,RY,RZ ..., --skinning, the seated angles --thigh-angle,
// --knee-angle, --trunk-angle and the placement --h-point X,Y,Z; and the seat report as JSON.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "manikin/manikin.h"

namespace cli {

struct PoseRequest {
  std::string posture;              // "" = the command's default
  std::vector<std::string> joints;  // BONE=RX,RY,RZ
  int skinning = MNK_SKINNING_DUAL_QUATERNION;
  mnk_seat_angles seat = {NAN, NAN, NAN};
  std::string h_point_text;         // X,Y,Z

  // Filled by resolve(): what options() points into.
  std::vector<std::string> bones;
  std::vector<mnk_joint_rotation> rotations;
  double h_point[3] = {0, 0, 0};

  // Anything asked beyond the posture's name (angles, rotations, placement).
  bool adjusted() const;
  // The options for mnk_body_pose (pointing into this request); call resolve() first.
  mnk_pose_options options(const std::string& default_posture) const;
};

// Adds the options to `app`. The posture's description names the known postures.
void add_pose_options(CLI::App& app, PoseRequest& request);

// Parses --joint and --h-point; the usage error's exit code when one is malformed.
std::optional<int> resolve(PoseRequest& request, const std::string& command);

// The seat report of a posed body as JSON (mm, degrees).
nlohmann::ordered_json seat_json(const mnk_seat_report& r);

// Poses `mesh` as `request` asks ("rest" unless it names a posture); NULL after printing why.
mnk_posed_body* pose_body(const mnk_poser* poser, const mnk_mesh* mesh, const PoseRequest& request,
                          const std::string& default_posture);

}  // namespace cli
