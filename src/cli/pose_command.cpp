// manikin pose BODY -o OUT [--posture NAME] [--joint BONE=rx,ry,rz ...] [--skinning dq|linear]
//   [--skeleton FILE.json] [--shared DIR]: poses a body in template topology and writes the
//   posed mesh; --skeleton writes its posed joints, bones and parents as JSON.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "manikin/manikin.h"
#include "shared_dir.h"

namespace cli {
namespace {

// "BONE=rx,ry,rz" -> a rotation; false when malformed.
bool parse_joint(const std::string& text, std::string& bone, double degrees[3]) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) return false;
  bone = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  for (int k = 0; k < 3; ++k) {
    const auto comma = rest.find(',');
    if ((k < 2) != (comma != std::string::npos)) return false;
    if (!parse_double(k < 2 ? rest.substr(0, comma) : rest, degrees[k])) return false;
    if (k < 2) rest = rest.substr(comma + 1);
  }
  return true;
}

nlohmann::ordered_json skeleton_json(const mnk_poser* poser, const mnk_posed_body* posed, const std::string& posture) {
  std::vector<double> J(3 * mnk_poser_joint_count(poser));
  size_t needed = 0;
  mnk_posed_body_joints(posed, J.data(), J.size(), &needed);
  nlohmann::ordered_json doc;
  doc["posture"] = posture;
  doc["units"] = "mm";
  doc["seat_height"] = json_number(mnk_posed_body_seat_height(posed));
  auto& joints = doc["joints"] = nlohmann::ordered_json::object();
  for (size_t j = 0; j < mnk_poser_joint_count(poser); ++j)
    joints[mnk_poser_joint_name(poser, j)] = {J[3 * j], J[3 * j + 1], J[3 * j + 2]};
  auto& bones = doc["bones"] = nlohmann::ordered_json::array();
  for (size_t b = 0; b < mnk_poser_bone_count(poser); ++b) {
    mnk_bone_info info;
    mnk_poser_bone(poser, b, &info);
    mnk_bone_info parent{};
    if (info.parent >= 0) mnk_poser_bone(poser, static_cast<size_t>(info.parent), &parent);
    bones.push_back({{"name", info.name},
                     {"parent", info.parent >= 0 ? nlohmann::ordered_json(parent.name) : nlohmann::ordered_json()},
                     {"head", mnk_poser_joint_name(poser, static_cast<size_t>(info.head))},
                     {"tail", mnk_poser_joint_name(poser, static_cast<size_t>(info.tail))}});
  }
  return doc;
}

}  // namespace

int pose_command(const Args& args) {
  std::string in, out, posture = "rest", skeleton_out, shared;
  std::vector<std::string> joints;
  int skinning = MNK_SKINNING_DUAL_QUATERNION;
  CLI::App app = command_app("pose",
                             "Poses a body in template topology (mm, Y up): a named posture (rest, standing, seated,\n"
                             "elbow_flexed, reach_forward, span, overhead, tpose, seated_overhead, seated_leg_extended,\n"
                             "arm_side_elbow_flexed) and/or bone rotations, then writes the posed mesh. Angles are defined on the body's own skeleton (docs/skeleton.md).");
  app.add_option("body", in, "the rest body (template topology)")->required();
  app.add_option("-o,--output", out, "the posed mesh file to write")->required();
  app.add_option("--posture", posture, "a named posture (default rest)");
  app.add_option("--joint", joints, "BONE=rx,ry,rz: Euler degrees in the bone's rest frame, after the posture")
      ->type_name("BONE=RX,RY,RZ");
  add_choice<int>(app, "--skinning", skinning, {{"dq", MNK_SKINNING_DUAL_QUATERNION}, {"linear", MNK_SKINNING_LINEAR}},
                  "dual quaternion (default) or linear blend");
  app.add_option("--skeleton", skeleton_out, "also write the posed skeleton (joints, bones, parents) as JSON");
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;

  std::vector<std::string> bones(joints.size());
  std::vector<mnk_joint_rotation> rotations(joints.size());
  for (size_t k = 0; k < joints.size(); ++k) {
    if (!parse_joint(joints[k], bones[k], rotations[k].degrees))
      return usage_error("pose", "--joint '" + joints[k] + "' is not BONE=rx,ry,rz (degrees)");
    rotations[k].bone = bones[k].c_str();
  }
  mnk_poser* poser = nullptr;
  if (mnk_poser_new(&poser, shared_dir(shared).c_str()) != MNK_OK) return report_failure("cannot load the rig");
  mnk_mesh* body = nullptr;
  if (mnk_mesh_read(&body, in.c_str(), nullptr) != MNK_OK) {
    mnk_poser_free(poser);
    return report_failure("cannot read " + in);
  }
  mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
  o.posture = posture.c_str();
  o.rotations = rotations.data();
  o.n_rotations = rotations.size();
  o.skinning = skinning;
  mnk_posed_body* posed = nullptr;
  int rc = mnk_body_pose(&posed, poser, body, &o);
  int exit = kOk;
  if (rc != MNK_OK) {
    exit = report_failure("cannot pose " + in);
  } else {
    mnk_mesh* m = nullptr;
    rc = mnk_posed_body_mesh(&m, posed);
    if (rc == MNK_OK) rc = mnk_mesh_write(m, out.c_str(), nullptr);
    mnk_mesh_free(m);
    if (rc != MNK_OK) exit = report_failure("cannot write " + out);
    if (exit == kOk && !skeleton_out.empty()) {
      std::ofstream f(skeleton_out);
      f << skeleton_json(poser, posed, posture).dump(2) << "\n";
      if (!f) {
        std::fprintf(stderr, "manikin pose: cannot write %s\n", skeleton_out.c_str());
        exit = kFailure;
      }
    }
  }
  mnk_posed_body_free(posed);
  mnk_mesh_free(body);
  mnk_poser_free(poser);
  return exit;
}

}  // namespace cli
