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
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
