// manikin pose BODY -o OUT [--posture NAME] [--joint BONE=rx,ry,rz ...] [--skinning dq|linear]
//   [--thigh-angle DEG --knee-angle DEG --trunk-angle DEG] [--h-point X,Y,Z]
//   [--skeleton FILE.json] [--shared DIR]: poses a body in template topology and writes the
//   posed mesh (.glb/.gltf: with its posed skeleton); --skeleton writes its posed joints, bones,
//   parents and seat report as JSON.
#include <cstdio>
#include <string>
#include <vector>

#include "body_output.h"
#include "cli_common.h"
#include "pose_options.h"
#include "manikin/manikin.h"
#include "report_file.h"
#include "shared_dir.h"

namespace cli {
namespace {

nlohmann::ordered_json skeleton_json(const mnk_poser* poser, const mnk_posed_body* posed, const std::string& posture,
                                     const mnk_template* tmpl) {
  std::vector<double> J(3 * mnk_poser_joint_count(poser));
  size_t needed = 0;
  mnk_posed_body_joints(posed, J.data(), J.size(), &needed);
  nlohmann::ordered_json doc;
  doc["posture"] = posture;
  doc["units"] = "mm";
  doc["seat_height"] = json_number(mnk_posed_body_seat_height(posed));
  mnk_seat_report seat = MNK_SEAT_REPORT_INIT;
  if (tmpl && mnk_posed_body_seat_report(posed, tmpl, &seat) == MNK_OK) doc["seat"] = seat_json(seat);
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
  std::string in, out, skeleton_out, shared;
  PoseRequest request;
  CLI::App app = command_app("pose",
                             "Poses a body in template topology (mm, Y up): a named posture (rest, standing, seated,\n"
                             "elbow_flexed, reach_forward, span, overhead, tpose, seated_overhead, seated_leg_extended,\n"
                             "arm_side_elbow_flexed) and/or bone rotations, then writes\n"
                             "the posed mesh (.glb/.gltf: with the posed skeleton, skin and landmarks). Angles are\n"
                             "defined on the body's own skeleton (docs/skeleton.md); seated postures take the thigh,\n"
                             "knee and trunk angles and --h-point places the body by its hip-joint centre.");
  app.add_option("body", in, "the rest body (template topology)")->required();
  app.add_option("-o,--output", out, "the posed body file to write (.stl .ply .obj .off .glb .gltf)")->required();
  add_pose_options(app, request);
  app.add_option("--skeleton", skeleton_out, "also write the posed skeleton (joints, bones, parents, seat) as JSON");
  add_shared_dir_option(app, shared);
  if (const auto exit = parse_options(app, args)) return *exit;
  if (const auto exit = resolve(request, "pose")) return *exit;

  BodyWriter writer(shared_dir(shared));
  const mnk_poser* poser = writer.poser();
  if (!poser || !writer.prepare(out)) return kFailure;
  mnk_mesh* body = nullptr;
  if (mnk_mesh_read(&body, in.c_str(), nullptr) != MNK_OK) return report_failure("cannot read " + in);
  const std::string posture = request.posture.empty() ? "rest" : request.posture;
  mnk_posed_body* posed = pose_body(poser, body, request, "rest");
  int exit = posed ? kOk : kFailure;
  if (posed) {
    BodyExtras extras;
    extras.posed = posed;
    if (writer.write(out, nullptr, extras) != MNK_OK) exit = report_failure("cannot write " + out);
  }
  if (exit == kOk && !skeleton_out.empty()) {
    const mnk_template* tmpl = writer.tmpl();
    if (!tmpl) {
      std::fprintf(stderr, "manikin pose: cannot write %s\n", skeleton_out.c_str());
      exit = kFailure;
    } else if (!write_report(skeleton_out, skeleton_json(poser, posed, posture, tmpl).dump(2) + "\n")) {
      exit = kFailure;
    }
  }
  mnk_posed_body_free(posed);
  mnk_mesh_free(body);
  return exit;
}

}  // namespace cli
