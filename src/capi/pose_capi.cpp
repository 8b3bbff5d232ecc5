// C API of the skeleton and posing (include/manikin/pose.h).
#include <cmath>
#include <memory>

#include "capi/guard.h"
#include "capi/handles.h"
#include "capi/measure_handles.h"
#include "capi/pose_handles.h"
#include "manikin/pose.h"
#include "body/joint_points.h"
#include "pose/pose.h"
#include "pose/seat.h"

using mnk::capi::guard;
using mnk::capi::require;

static_assert(MNK_SKINNING_LINEAR == static_cast<int>(mnk::pose::Skinning::LinearBlend) &&
                  MNK_SKINNING_DUAL_QUATERNION == static_cast<int>(mnk::pose::Skinning::DualQuaternion),
              "mnk_skinning must match mnk::pose::Skinning");

extern "C" {

int mnk_poser_new(mnk_poser** out, const char* shared_dir) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(shared_dir, "shared_dir");
    auto h = std::make_unique<mnk_poser>();
    h->poser = std::make_shared<const mnk::pose::Poser>(shared_dir);
    *out = h.release();
  });
}

void mnk_poser_free(mnk_poser* poser) { delete poser; }

size_t mnk_poser_posture_count(const mnk_poser* poser) {
  return poser ? mnk::pose::builtin_postures().size() : 0;
}

const char* mnk_poser_posture_name(const mnk_poser* poser, size_t index) {
  const auto& p = mnk::pose::builtin_postures();
  return poser && index < p.size() ? p[index].name.c_str() : nullptr;
}

size_t mnk_poser_bone_count(const mnk_poser* poser) { return poser ? poser->poser->rig().bones.size() : 0; }
size_t mnk_poser_joint_count(const mnk_poser* poser) { return poser ? poser->poser->rig().joints.size() : 0; }

int mnk_poser_bone(const mnk_poser* poser, size_t index, mnk_bone_info* out) {
  return guard(__func__, [&] {
    require(poser, "poser");
    require(out, "out");
    const auto& bones = poser->poser->rig().bones;
    if (index >= bones.size())
      throw mnk::RangeError("bone index " + std::to_string(index) + " is outside [0, " + std::to_string(bones.size()) +
                            ")");
    const auto& b = bones[index];
    out->name = b.name.c_str();
    out->parent = b.parent;
    out->head = b.head;
    out->tail = b.tail;
  });
}

const char* mnk_poser_joint_name(const mnk_poser* poser, size_t index) {
  if (!poser || index >= poser->poser->rig().joints.size()) return nullptr;
  return poser->poser->rig().joints[index].name.c_str();
}

MNK_CAPI_DEFINE_INIT(mnk_pose_options, MNK_POSE_OPTIONS, opts)

int mnk_body_pose(mnk_posed_body** out, const mnk_poser* poser, const mnk_mesh* body, const mnk_pose_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(poser, "poser");
    require(body, "body");
    mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
    if (opts) {
      mnk::capi::check_struct_version(opts->version, MNK_POSE_OPTIONS_VERSION, "mnk_pose_options");
      o = *opts;
    }
    if (o.skinning != MNK_SKINNING_LINEAR && o.skinning != MNK_SKINNING_DUAL_QUATERNION)
      throw mnk::InvalidInputError("skinning " + std::to_string(o.skinning) + " is not an mnk_skinning");
    if (o.keep_floor != 0 && o.keep_floor != 1) throw mnk::InvalidInputError("keep_floor must be 0 or 1");
    if (o.n_rotations > 0) require(o.rotations, "opts->rotations");
    std::vector<mnk::pose::JointRotation> rotations;
    for (size_t i = 0; i < o.n_rotations; ++i) {
      if (!o.rotations[i].bone) throw mnk::InvalidInputError("opts->rotations[" + std::to_string(i) + "].bone is NULL");
      rotations.push_back({o.rotations[i].bone,
                           Eigen::Vector3d(o.rotations[i].degrees[0], o.rotations[i].degrees[1], o.rotations[i].degrees[2])});
    }
    const auto expected = poser->poser->regressor().vertex_count();
    if (static_cast<int64_t>(body->mesh.vertex_count()) != expected)
      throw mnk::TopologyError("the body has " + std::to_string(body->mesh.vertex_count()) + " vertices, the template " +
                               std::to_string(expected));
    mnk::pose::PoseOptions po;
    po.skinning = static_cast<mnk::pose::Skinning>(o.skinning);
    po.keep_floor = o.keep_floor == 1;
    if (o.version >= 2 && o.seat) po.seat = {o.seat->thigh, o.seat->knee, o.seat->trunk};
    if (o.version >= 2 && o.h_point) po.h_point = Eigen::Vector3d(o.h_point[0], o.h_point[1], o.h_point[2]);
    auto h = std::make_unique<mnk_posed_body>();
    h->posed = poser->poser->pose(body->mesh.V, o.posture ? o.posture : "rest", rotations, po);
    h->mesh = body->mesh;
    h->mesh.V = h->posed.V;
    h->poser = poser->poser;
    *out = h.release();
  });
}

void mnk_posed_body_free(mnk_posed_body* posed) { delete posed; }

int mnk_posed_body_mesh(mnk_mesh** out, const mnk_posed_body* posed) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(posed, "posed");
    auto h = std::make_unique<mnk_mesh>();
    h->mesh = posed->mesh;
    *out = h.release();
  });
}

int mnk_posed_body_joints(const mnk_posed_body* posed, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(posed, "posed");
    const auto& J = posed->posed.joints;
    mnk::capi::copy_out(__func__, J.data(), static_cast<std::size_t>(J.size()), buffer, capacity, needed);
  });
}

int mnk_posed_body_rest_joints(const mnk_posed_body* posed, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(posed, "posed");
    const auto& J = posed->posed.rest.joints;
    mnk::capi::copy_out(__func__, J.data(), static_cast<std::size_t>(J.size()), buffer, capacity, needed);
  });
}

int mnk_posed_body_vertex_transforms(const mnk_posed_body* posed, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(posed, "posed");
    const auto& M = posed->posed.vertex_transforms;
    std::vector<double> flat;
    flat.reserve(12 * M.size());
    for (const auto& m : M)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) flat.push_back(m(r, c));
    mnk::capi::copy_out(__func__, flat.data(), flat.size(), buffer, capacity, needed);
  });
}

int mnk_posed_body_landmarks(const mnk_posed_body* posed, const mnk_template* tmpl, double* buffer, size_t capacity,
                             size_t* needed) {
  return guard(__func__, [&] {
    require(posed, "posed");
    require(tmpl, "tmpl");
    const auto& L = tmpl->t.landmarks;
    std::vector<double> flat;
    flat.reserve(3 * L.size());
    for (const auto& l : L.all()) {
      const Eigen::Vector3d p = mnk::measure::landmark_position(l, posed->mesh.V);
      flat.insert(flat.end(), {p.x(), p.y(), p.z()});
    }
    mnk::capi::copy_out(__func__, flat.data(), flat.size(), buffer, capacity, needed);
  });
}

double mnk_posed_body_seat_height(const mnk_posed_body* posed) {
  return posed ? posed->posed.seat_height : std::nan("");
}

int mnk_seat_report_init(mnk_seat_report* report, uint32_t version) {
  return mnk::capi::init_struct(__func__, report, "report", version, MNK_SEAT_REPORT_VERSION, "mnk_seat_report",
                                mnk_seat_report MNK_SEAT_REPORT_INIT);
}

int mnk_posed_body_seat_report(const mnk_posed_body* posed, const mnk_template* tmpl, mnk_seat_report* out) {
  return guard(__func__, [&] {
    require(posed, "posed");
    require(tmpl, "tmpl");
    require(out, "out");
    mnk::capi::check_struct_version(out->version, MNK_SEAT_REPORT_VERSION, "mnk_seat_report");
    if (tmpl->t.mesh.V.rows() != posed->mesh.V.rows())
      throw mnk::TopologyError("the template has " + std::to_string(tmpl->t.mesh.V.rows()) + " vertices, the body " +
                               std::to_string(posed->mesh.V.rows()));
    const mnk::pose::SeatGeometry g = mnk::pose::seat_geometry(posed->poser->rig(), posed->posed.joints);
    Eigen::Vector3d eyes = Eigen::Vector3d::Zero();
    int found = 0;
    for (const auto& l : mnk::body::protocol_joint_points(tmpl->t))
      if (l.id == "joint_l_eye" || l.id == "joint_r_eye") {
        eyes += 0.5 * mnk::measure::landmark_position(l, posed->mesh.V);
        ++found;
      }
    if (found != 2) throw mnk::InternalError("the template's eye joint points are missing");
    for (int c = 0; c < 3; ++c) {
      out->h_point[c] = g.h_point[c];
      out->eye_point[c] = eyes[c];
    }
    out->seat_height = posed->posed.seat_height;
    for (int s = 0; s < 2; ++s) {
      out->thigh_angle[s] = g.thigh[s];
      out->knee_angle[s] = g.knee[s];
    }
    out->trunk_angle = g.trunk;
  });
}

}  // extern "C"
