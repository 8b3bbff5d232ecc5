/* The posing part of the C API: skeleton queries, mnk_body_pose, outputs and errors. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "manikin/manikin.h"

static const char *shared_dir(void) {
  const char *env = getenv("MANIKIN_SHARED_DIR");
  return env && *env ? env : MANIKIN_DEFAULT_SHARED_DIR;
}

static int find_joint(const mnk_poser *p, const char *name) {
  size_t j;
  for (j = 0; j < mnk_poser_joint_count(p); ++j)
    if (strcmp(mnk_poser_joint_name(p, j), name) == 0) return (int)j;
  return -1;
}

static void skeleton_is_described(void **state) {
  mnk_poser *p = NULL;
  mnk_bone_info b;
  size_t i, seated = 0;
  (void)state;
  assert_int_equal(mnk_poser_new(&p, shared_dir()), MNK_OK);
  assert_int_equal(mnk_poser_bone_count(p), 163);
  assert_int_equal(mnk_poser_joint_count(p), 326);
  for (i = 0; i < mnk_poser_bone_count(p); ++i) {
    assert_int_equal(mnk_poser_bone(p, i, &b), MNK_OK);
    assert_true(b.parent < (int32_t)i);
  }
  assert_int_equal(mnk_poser_bone(p, 163, &b), MNK_ERANGE);
  assert_null(mnk_poser_joint_name(p, 326));
  for (i = 0; i < mnk_poser_posture_count(p); ++i) seated += strcmp(mnk_poser_posture_name(p, i), "seated") == 0;
  assert_int_equal(seated, 1);
  assert_null(mnk_poser_posture_name(p, mnk_poser_posture_count(p)));
  mnk_poser_free(p);
  mnk_poser_free(NULL);
  assert_int_equal(mnk_poser_new(&p, "/nonexistent"), MNK_EIO);
  assert_null(p);
}

static void seated_template(void **state) {
  mnk_poser *p = NULL;
  mnk_template *t = NULL;
  mnk_mesh *body = NULL, *posed_mesh = NULL;
  mnk_posed_body *posed = NULL;
  mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
  mnk_joint_rotation r = {"lowerleg01.L", {10, 0, 0}};
  double *J, *M, *L;
  size_t needed = 0;
  int hip, knee;
  double dy;
  (void)state;
  assert_int_equal(mnk_poser_new(&p, shared_dir()), MNK_OK);
  assert_int_equal(mnk_template_load(&t, shared_dir()), MNK_OK);
  assert_int_equal(mnk_template_mesh(&body, t, MNK_UP_Y), MNK_OK);
  o.posture = "seated";
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_OK);
  assert_int_equal(mnk_posed_body_joints(posed, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 3 * 326);
  J = malloc(needed * sizeof *J);
  assert_int_equal(mnk_posed_body_joints(posed, J, needed, NULL), MNK_OK);
  hip = find_joint(p, "upperleg01.L____head");
  knee = find_joint(p, "lowerleg01.L____head");
  dy = J[3 * knee + 1] - J[3 * hip + 1];
  assert_true(fabs(dy) < 0.02 * fabs(J[3 * knee + 2] - J[3 * hip + 2])); /* thigh horizontal */
  assert_true(mnk_posed_body_seat_height(posed) > 300 && mnk_posed_body_seat_height(posed) < 600);
  assert_int_equal(mnk_posed_body_vertex_transforms(posed, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 12 * 13380);
  M = malloc(needed * sizeof *M);
  assert_int_equal(mnk_posed_body_vertex_transforms(posed, M, needed, NULL), MNK_OK);
  assert_int_equal(mnk_posed_body_landmarks(posed, t, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 3 * mnk_template_landmark_count(t));
  L = malloc(needed * sizeof *L);
  assert_int_equal(mnk_posed_body_landmarks(posed, t, L, needed, NULL), MNK_OK);
  assert_int_equal(mnk_posed_body_mesh(&posed_mesh, posed), MNK_OK);
  assert_int_equal(mnk_mesh_vertex_count(posed_mesh), 13380);
  mnk_posed_body_free(posed);
  posed = NULL;
  /* explicit rotations by bone name; an unknown bone or posture is named */
  o.rotations = &r;
  o.n_rotations = 1;
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_OK);
  mnk_posed_body_free(posed);
  posed = NULL;
  r.bone = "no-such-bone";
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_ENOTFOUND);
  assert_non_null(strstr(mnk_error_last()->message, "no-such-bone"));
  o.n_rotations = 0;
  o.posture = "kneeling";
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_ENOTFOUND);
  assert_non_null(strstr(mnk_error_last()->message, "kneeling"));
  o.posture = NULL;
  o.skinning = 7;
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_EINVAL);
  o.skinning = MNK_SKINNING_LINEAR;
  o.version = 99;
  assert_int_equal(mnk_body_pose(&posed, p, body, &o), MNK_EVERSION);
  assert_null(posed);
  assert_int_equal(mnk_body_pose(&posed, p, NULL, NULL), MNK_EINVAL);
  assert_true(isnan(mnk_posed_body_seat_height(NULL)));
  free(J);
  free(M);
  free(L);
  mnk_mesh_free(posed_mesh);
  mnk_mesh_free(body);
  mnk_template_free(t);
  mnk_poser_free(p);
}

static int find_landmark(const mnk_template *t, const char *id) {
  size_t i;
  mnk_landmark_info info;
  for (i = 0; i < mnk_template_landmark_count(t); ++i)
    if (mnk_template_landmark(t, i, &info) == MNK_OK && strcmp(info.id, id) == 0) return (int)i;
  return -1;
}

static double distance3(const double *a, const double *b) {
  return sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

/* Synthesized bodies (the default model) seated at requested angles: the seat report's thigh,
 * knee (both sides) and trunk angles within 1 degree of the request, the H-point exactly where
 * it was placed, the body still closed, and the flesh following the skeleton (the template's
 * knee joint point on the posed surface near the posed skeleton's knee). */
static void seated_synthesized_bodies(void **state) {
  struct {
    int gender;
    double stature, weight;
    mnk_seat_angles seat;
  } cases[] = {{MNK_GENDER_FEMALE, 1530, 55, {0, 90, NAN}},
               {MNK_GENDER_MALE, 1880, 95, {10, 110, 22}},
               {MNK_GENDER_FEMALE, 1700, 90, {-5, 75, -5}},
               {MNK_GENDER_MALE, 1700, 65, {20, 130, 40}}};
  const double place[3] = {120.0, 480.0, -35.0};
  mnk_model *model = NULL;
  mnk_synth *synth = NULL;
  mnk_poser *p = NULL;
  mnk_template *t = NULL;
  size_t c, needed = 0;
  int knee_joint, knee_point;
  (void)state;
  assert_int_equal(mnk_model_open(&model, MANIKIN_DEFAULT_MODEL, NULL), MNK_OK);
  assert_int_equal(mnk_synth_new(&synth, model), MNK_OK);
  assert_int_equal(mnk_poser_new(&p, shared_dir()), MNK_OK);
  assert_int_equal(mnk_template_load(&t, shared_dir()), MNK_OK);
  knee_joint = find_joint(p, "lowerleg01.L____head");
  knee_point = find_landmark(t, "joint_l_knee");
  assert_true(knee_joint >= 0 && knee_point >= 0);
  for (c = 0; c < sizeof cases / sizeof cases[0]; ++c) {
    mnk_synth_item items[2] = {{"stature", 0}, {"weight", 0}};
    mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
    mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
    mnk_seat_report r = MNK_SEAT_REPORT_INIT;
    mnk_mesh_report mr = MNK_MESH_REPORT_INIT;
    mnk_body *body = NULL;
    mnk_mesh *rest = NULL, *seated = NULL;
    mnk_posed_body *posed = NULL;
    double *J, *L;
    int s;
    items[0].value = cases[c].stature;
    items[1].value = cases[c].weight;
    req.gender = cases[c].gender;
    req.items = items;
    req.item_count = 2;
    req.extrapolation = 0.1;
    assert_int_equal(mnk_synth_generate(&body, synth, &req), MNK_OK);
    assert_int_equal(mnk_body_mesh(&rest, body), MNK_OK);
    o.posture = "seated";
    o.seat = &cases[c].seat;
    o.h_point = place;
    assert_int_equal(mnk_body_pose(&posed, p, rest, &o), MNK_OK);
    assert_int_equal(mnk_posed_body_seat_report(posed, t, &r), MNK_OK);
    printf("case %zu: thigh %.3f %.3f knee %.3f %.3f trunk %.3f; H-point %.9f %.9f %.9f; eye %.1f %.1f %.1f\n", c,
           r.thigh_angle[0], r.thigh_angle[1], r.knee_angle[0], r.knee_angle[1], r.trunk_angle, r.h_point[0],
           r.h_point[1], r.h_point[2], r.eye_point[0], r.eye_point[1], r.eye_point[2]);
    for (s = 0; s < 2; ++s) {
      assert_true(fabs(r.thigh_angle[s] - cases[c].seat.thigh) < 1.0);
      assert_true(fabs(r.knee_angle[s] - cases[c].seat.knee) < 1.0);
    }
    if (!isnan(cases[c].seat.trunk)) assert_true(fabs(r.trunk_angle - cases[c].seat.trunk) < 1.0);
    for (s = 0; s < 3; ++s) assert_true(fabs(r.h_point[s] - place[s]) < 1e-9);
    assert_true(r.eye_point[1] - r.h_point[1] > 500 && r.eye_point[1] - r.h_point[1] < 900);
    assert_true(r.seat_height < r.h_point[1] && r.seat_height > r.h_point[1] - 200);
    assert_int_equal(mnk_posed_body_mesh(&seated, posed), MNK_OK);
    assert_int_equal(mnk_mesh_validate(seated, &mr), MNK_OK);
    assert_int_equal(mr.is_watertight, 1);
    J = malloc(3 * mnk_poser_joint_count(p) * sizeof *J);
    assert_int_equal(mnk_posed_body_joints(posed, J, 3 * mnk_poser_joint_count(p), NULL), MNK_OK);
    mnk_posed_body_landmarks(posed, t, NULL, 0, &needed);
    L = malloc(needed * sizeof *L);
    assert_int_equal(mnk_posed_body_landmarks(posed, t, L, needed, NULL), MNK_OK);
    printf("  surface knee joint point to the skeleton's knee: %.1f mm\n",
           distance3(&L[3 * knee_point], &J[3 * knee_joint]));
    assert_true(distance3(&L[3 * knee_point], &J[3 * knee_joint]) < 30.0);
    free(J);
    free(L);
    mnk_mesh_free(seated);
    mnk_posed_body_free(posed);
    mnk_mesh_free(rest);
    mnk_body_free(body);
  }
  /* seat angles need a seated posture and stay in their ranges; the report needs its struct */
  {
    mnk_body *body = NULL;
    mnk_mesh *rest = NULL;
    mnk_posed_body *posed = NULL;
    mnk_pose_options o = MNK_POSE_OPTIONS_INIT;
    mnk_seat_angles bad = {NAN, 30, NAN};
    mnk_seat_report r = MNK_SEAT_REPORT_INIT;
    mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
    assert_int_equal(mnk_synth_generate(&body, synth, &req), MNK_OK);
    assert_int_equal(mnk_body_mesh(&rest, body), MNK_OK);
    o.posture = "standing";
    o.seat = &bad;
    assert_int_equal(mnk_body_pose(&posed, p, rest, &o), MNK_EINVAL);
    assert_non_null(strstr(mnk_error_last()->message, "seated posture"));
    o.posture = "seated";
    assert_int_equal(mnk_body_pose(&posed, p, rest, &o), MNK_EINVAL);
    assert_non_null(strstr(mnk_error_last()->message, "knee angle"));
    /* a version 1 struct has no seat angles or placement: they are not read */
    o.version = 1;
    assert_int_equal(mnk_body_pose(&posed, p, rest, &o), MNK_OK);
    r.version = 0;
    assert_int_equal(mnk_posed_body_seat_report(posed, t, &r), MNK_EVERSION);
    assert_int_equal(mnk_seat_report_init(&r, MNK_SEAT_REPORT_VERSION), MNK_OK);
    assert_int_equal(mnk_posed_body_seat_report(posed, NULL, &r), MNK_EINVAL);
    mnk_posed_body_free(posed);
    mnk_mesh_free(rest);
    mnk_body_free(body);
  }
  mnk_template_free(t);
  mnk_poser_free(p);
  mnk_synth_free(synth);
  mnk_model_free(model);
}

static void wrong_topology_is_refused(void **state) {
  static const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  static const int32_t f[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  mnk_poser *p = NULL;
  mnk_mesh *m = NULL;
  mnk_posed_body *posed = NULL;
  mnk_pose_options o;
  (void)state;
  assert_int_equal(mnk_pose_options_init(&o, MNK_POSE_OPTIONS_VERSION), MNK_OK);
  assert_int_equal(o.skinning, MNK_SKINNING_DUAL_QUATERNION);
  assert_int_equal(mnk_poser_new(&p, shared_dir()), MNK_OK);
  assert_int_equal(mnk_mesh_new(&m, v, 4, f, 4), MNK_OK);
  assert_int_equal(mnk_body_pose(&posed, p, m, &o), MNK_ETOPOLOGY);
  assert_non_null(strstr(mnk_error_last()->message, "4 vertices"));
  mnk_mesh_free(m);
  mnk_poser_free(p);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(skeleton_is_described),
      cmocka_unit_test(seated_template),
      cmocka_unit_test(wrong_topology_is_refused),
      cmocka_unit_test(seated_synthesized_bodies),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
