#include "pose_options.h"

#include "cli_common.h"

namespace cli {
namespace {

// "a,b,c" -> three numbers; false when malformed.
bool parse_triple(std::string rest, double out[3]) {
  for (int k = 0; k < 3; ++k) {
    const auto comma = rest.find(',');
    if ((k < 2) != (comma != std::string::npos)) return false;
    if (!parse_double(k < 2 ? rest.substr(0, comma) : rest, out[k])) return false;
    if (k < 2) rest = rest.substr(comma + 1);
  }
  return true;
}

}  // namespace

bool PoseRequest::adjusted() const {
  return !joints.empty() || !h_point_text.empty() || !std::isnan(seat.thigh) || !std::isnan(seat.knee) ||
         !std::isnan(seat.trunk);
}

mnk_pose_options PoseRequest::options(const std::string& default_posture) const {
  mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
  o.posture = posture.empty() ? default_posture.c_str() : posture.c_str();
  o.rotations = rotations.data();
  o.n_rotations = rotations.size();
  o.skinning = skinning;
  if (!std::isnan(seat.thigh) || !std::isnan(seat.knee) || !std::isnan(seat.trunk)) o.seat = &seat;
  if (!h_point_text.empty()) o.h_point = h_point;
  return o;
}

void add_pose_options(CLI::App& app, PoseRequest& r) {
  app.add_option("--posture", r.posture,
                 "a named posture: rest, standing, seated, elbow_flexed, reach_forward, span, overhead, tpose");
  app.add_option("--joint", r.joints, "BONE=rx,ry,rz: Euler degrees in the bone's rest frame, after the posture")
      ->type_name("BONE=RX,RY,RZ");
  add_choice<int>(app, "--skinning", r.skinning, {{"dq", MNK_SKINNING_DUAL_QUATERNION}, {"linear", MNK_SKINNING_LINEAR}},
                  "dual quaternion (default) or linear blend");
  add_number(app, "--thigh-angle", r.seat.thigh, "seated: hip->knee above horizontal, degrees (default 0)")
      ->type_name("DEG");
  add_number(app, "--knee-angle", r.seat.knee, "seated: interior knee angle, degrees (default 90)")->type_name("DEG");
  add_number(app, "--trunk-angle", r.seat.trunk, "seated: hip->neck behind vertical, degrees (default: as the rest body)")
      ->type_name("DEG");
  app.add_option("--h-point", r.h_point_text, "place the posed body so that its H-point (hip-joint centre) is here, mm")
      ->type_name("X,Y,Z");
}

std::optional<int> resolve(PoseRequest& r, const std::string& command) {
  r.bones.assign(r.joints.size(), "");
  r.rotations.assign(r.joints.size(), mnk_joint_rotation{nullptr, {0, 0, 0}});
  for (std::size_t k = 0; k < r.joints.size(); ++k) {
    const auto eq = r.joints[k].find('=');
    if (eq == std::string::npos || eq == 0 || !parse_triple(r.joints[k].substr(eq + 1), r.rotations[k].degrees))
      return usage_error(command, "--joint '" + r.joints[k] + "' is not BONE=rx,ry,rz (degrees)");
    r.bones[k] = r.joints[k].substr(0, eq);
    r.rotations[k].bone = r.bones[k].c_str();
  }
  if (!r.h_point_text.empty() && !parse_triple(r.h_point_text, r.h_point))
    return usage_error(command, "--h-point '" + r.h_point_text + "' is not X,Y,Z (mm)");
  return std::nullopt;
}

nlohmann::ordered_json seat_json(const mnk_seat_report& r) {
  const auto point = [](const double p[3]) {
    return nlohmann::ordered_json{json_number(p[0]), json_number(p[1]), json_number(p[2])};
  };
  const auto sides = [](const double a[2]) {
    return nlohmann::ordered_json{{"left", json_number(a[0])}, {"right", json_number(a[1])}};
  };
  return {{"h_point", point(r.h_point)},         {"eye_point", point(r.eye_point)},
          {"seat_height", json_number(r.seat_height)}, {"thigh_angle", sides(r.thigh_angle)},
          {"knee_angle", sides(r.knee_angle)},   {"trunk_angle", json_number(r.trunk_angle)}};
}

mnk_posed_body* pose_body(const mnk_poser* poser, const mnk_mesh* mesh, const PoseRequest& request,
                          const std::string& default_posture) {
  const mnk_pose_options o = request.options(default_posture);
  mnk_posed_body* posed = nullptr;
  if (mnk_body_pose(&posed, poser, mesh, &o) != MNK_OK) {
    report_failure(std::string("cannot pose the body in posture '") + o.posture + "'");
    return nullptr;
  }
  return posed;
}

}  // namespace cli
