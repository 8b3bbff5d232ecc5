/*
 * manikin: the skeleton of a body and posing it.
 *
 * Any body in template topology (13,380 vertices; fitted, synthesized, deformed or scan-fitted)
 * gets its skeleton from its own surface: the 163 bones of the CC0 MakeHuman rig, with joint
 * positions from a regressor learned on MakeHuman compositions (docs/skeleton.md). A pose is a
 * named posture (the protocol postures of ANSUR II: "rest", "standing", "seated",
 * "elbow_flexed", "reach_forward", "span", "overhead", "tpose") and/or rotations of bones by
 * name; joint angles are defined on the body's own bones, so "thigh horizontal" holds on any
 * body. The result holds the posed mesh, its skeleton and, per vertex, the 3x4 matrix that maps
 * the rest vertex to the posed one (the posed body is linear in the rest vertices for a fixed
 * pose). Units and frame are the body's: mm, Y up, +Z forward, +X the body's left.
 *
 * Thread-safety: an mnk_poser and an mnk_posed_body are immutable once made; any number of
 * threads may use one at once. A posed body keeps what it needs of its poser (the poser may be
 * freed first) and does not refer to its input mesh.
 */
#ifndef MANIKIN_POSE_H
#define MANIKIN_POSE_H

#include "manikin/common.h"
#include "manikin/measure.h"
#include "manikin/mesh.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_poser mnk_poser;
typedef struct mnk_posed_body mnk_posed_body;

/* Reads the rig from shared_dir/data/makehuman-rig (default.mhskel, default_weights.mhw).
 * MNK_EIO / MNK_EPARSE / MNK_EINVAL name the file and what is wrong with it. */
MNK_API int mnk_poser_new(mnk_poser **out, const char *shared_dir);
MNK_API void mnk_poser_free(mnk_poser *poser);

/* The named postures; the name is borrowed from the poser (NULL for an index out of range). */
MNK_API size_t mnk_poser_posture_count(const mnk_poser *poser);
MNK_API const char *mnk_poser_posture_name(const mnk_poser *poser, size_t index);

/* The skeleton: bones (parents before children) and joints (each the head or tail of bones). */
MNK_API size_t mnk_poser_bone_count(const mnk_poser *poser);
MNK_API size_t mnk_poser_joint_count(const mnk_poser *poser);

typedef struct mnk_bone_info {
  const char *name;  /* e.g. "upperleg01.L" (.L = the body's left); borrowed from the poser */
  int32_t parent;    /* bone index, -1 for the root */
  int32_t head;      /* joint index of the bone's head (where it turns) */
  int32_t tail;      /* joint index of its tail */
} mnk_bone_info;

MNK_API int mnk_poser_bone(const mnk_poser *poser, size_t index, mnk_bone_info *out);
/* Joint names such as "lowerleg01.L____head"; borrowed; NULL for an index out of range. */
MNK_API const char *mnk_poser_joint_name(const mnk_poser *poser, size_t index);

typedef enum mnk_skinning {
  MNK_SKINNING_LINEAR = 0,         /* linear blend skinning */
  MNK_SKINNING_DUAL_QUATERNION = 1 /* dual quaternion skinning (default: keeps volume better) */
} mnk_skinning;

/* An explicit rotation of one bone, applied after the posture's rule for that bone: Euler
 * angles in degrees, X then Y then Z about the bone's rest frame (Y along the bone, X the normal
 * of its rotation plane, so rx is the flexion of a hinge such as the knee). */
typedef struct mnk_joint_rotation {
  const char *bone;
  double degrees[3];
} mnk_joint_rotation;

/* The angles of a seated posture, in degrees, defined on the body's skeleton (joint centres, as
 * the links of the SAE J826 H-point machine); a NaN keeps the posture's own angle (the "seated"
 * posture: thigh 0, knee 90, trunk as the rest body's).
 *   thigh  hip -> knee above horizontal, in the sagittal plane (> 0: knees up); -45..60
 *   knee   interior angle at the knee between thigh and shank (180: straight); 40..180
 *   trunk  hip-joint centre -> neck base (neck01 head) behind vertical, in the sagittal plane
 *          (0: upright, > 0: reclined); -30..60. The legs keep their aims when the trunk turns. */
typedef struct mnk_seat_angles {
  double thigh;
  double knee;
  double trunk;
} mnk_seat_angles;

#define MNK_POSE_OPTIONS_VERSION 2
typedef struct mnk_pose_options {
  uint32_t version;                     /* MNK_POSE_OPTIONS_VERSION */
  const char *posture;                  /* a posture name; NULL means "rest" */
  const mnk_joint_rotation *rotations;  /* n_rotations entries, or NULL */
  size_t n_rotations;
  int skinning;                         /* mnk_skinning; default MNK_SKINNING_DUAL_QUATERNION */
  int keep_floor;                       /* 1 (default): lowest vertex stays at the rest body's height */
  /* version >= 2: */
  const mnk_seat_angles *seat;          /* seated postures only (MNK_EINVAL otherwise); NULL: the posture's */
  const double *h_point;                /* 3 doubles: translate the posed body so that its H-point (the
                                           hip-joint centre, mnk_seat_report) lands there, instead of
                                           keep_floor; NULL: no placement */
} mnk_pose_options;
#define MNK_POSE_OPTIONS_INIT { MNK_POSE_OPTIONS_VERSION, NULL, NULL, 0, MNK_SKINNING_DUAL_QUATERNION, 1, NULL, NULL }
MNK_API int mnk_pose_options_init(mnk_pose_options *opts, uint32_t version);

/* Poses `body` (template topology, rest posture as given). opts may be NULL (rest).
 * MNK_ETOPOLOGY for a body of another vertex count, MNK_EINVAL for non-finite coordinates or a
 * bad option, MNK_ENOTFOUND naming an unknown posture or bone. */
MNK_API int mnk_body_pose(mnk_posed_body **out, const mnk_poser *poser, const mnk_mesh *body,
                          const mnk_pose_options *opts);
MNK_API void mnk_posed_body_free(mnk_posed_body *posed);

/* A copy of the posed mesh (the input's faces; caller frees it). */
MNK_API int mnk_posed_body_mesh(mnk_mesh **out, const mnk_posed_body *posed);
/* Posed joint positions, 3 doubles per joint in mnk_poser_joint_name order. */
MNK_API int mnk_posed_body_joints(const mnk_posed_body *posed, double *buffer, size_t capacity, size_t *needed);
/* The body's joints before posing (its rest skeleton), same layout. */
MNK_API int mnk_posed_body_rest_joints(const mnk_posed_body *posed, double *buffer, size_t capacity,
                                       size_t *needed);
/* Per vertex the 3x4 matrix M (12 doubles, row-major) with posed = M [rest; 1]. */
MNK_API int mnk_posed_body_vertex_transforms(const mnk_posed_body *posed, double *buffer, size_t capacity,
                                             size_t *needed);
/* The template's landmarks (mnk_template_landmark order) on the posed body, 3 doubles each. */
MNK_API int mnk_posed_body_landmarks(const mnk_posed_body *posed, const mnk_template *tmpl, double *buffer,
                                     size_t capacity, size_t *needed);
/* Seated postures: the height of the seat plane (lowest point of the trunk and thighs), mm;
 * NaN for other postures or a NULL handle. */
MNK_API double mnk_posed_body_seat_height(const mnk_posed_body *posed);

/* What a seat engineer reads off a posed body (mm, degrees; angles as in mnk_seat_angles, taken
 * on the posed skeleton). An output struct: set `version` (MNK_SEAT_REPORT_INIT or
 * mnk_seat_report_init) before the call. */
#define MNK_SEAT_REPORT_VERSION 1
typedef struct mnk_seat_report {
  uint32_t version;       /* set by the caller: MNK_SEAT_REPORT_VERSION */
  double h_point[3];      /* the H-point proxy: the hip-joint centre (mid-point of the two hip joints) */
  double eye_point[3];    /* the mid-point of the two eye centres (the template's eye joint points) */
  double seat_height;     /* mnk_posed_body_seat_height (NaN unless seated) */
  double thigh_angle[2];  /* left, right */
  double knee_angle[2];   /* left, right */
  double trunk_angle;
} mnk_seat_report;
#define MNK_SEAT_REPORT_INIT { MNK_SEAT_REPORT_VERSION, { 0.0, 0.0, 0.0 }, { 0.0, 0.0, 0.0 }, 0.0, { 0.0, 0.0 }, \
                               { 0.0, 0.0 }, 0.0 }
MNK_API int mnk_seat_report_init(mnk_seat_report *report, uint32_t version);

/* The seat report of a posed body (any posture; meant for the seated ones). tmpl gives the eye
 * points. */
MNK_API int mnk_posed_body_seat_report(const mnk_posed_body *posed, const mnk_template *tmpl, mnk_seat_report *out);

#ifdef __cplusplus
}
#endif

#endif
