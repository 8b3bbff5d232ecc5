/* The shape-model queries of mnk_model and the synthesis API (manikin/synth.h) as a C host uses
 * them, on the small shape model of shape_model_fixture (40 train bodies per gender). */
#include <math.h>
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "manikin/manikin.h"

static const char *shape_model_path(void) {
  const char *p = getenv("MANIKIN_TEST_SHAPE_MODEL");
  return p && *p ? p : "small-shape-model.mnk";
}

static const char *shared_dir(void) {
  const char *p = getenv("MANIKIN_SHARED_DIR");
  return p && *p ? p : MANIKIN_DEFAULT_SHARED_DIR;
}

static mnk_model *open_model(void) {
  mnk_model *m = NULL;
  assert_int_equal(mnk_model_open(&m, shape_model_path(), NULL), MNK_OK);
  return m;
}

static void assert_message_has(const char *part) {
  const char *message = mnk_error_last()->message;
  if (!strstr(message, part)) fail_msg("error message '%s' does not name '%s'", message, part);
}

/* The middle of the female range of `id`. */
static double mid_range(const mnk_model *m, const char *id) {
  double lo = 0, hi = 0;
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_FEMALE, id, &lo, &hi), MNK_OK);
  return 0.5 * (lo + hi);
}

static void queries_describe_the_shape_model(void **state) {
  mnk_model *m = open_model();
  char id[64];
  size_t needed = 0, n = 0, k, females = 0, males = 0;
  double lo = 0, hi = 0;
  mnk_model_item_info info = MNK_MODEL_ITEM_INFO_INIT;
  int found_stature = 0;
  (void)state;
  assert_int_equal(mnk_model_has_shape(m), 1);
  assert_int_equal(mnk_model_has_shape(NULL), 0);
  n = mnk_model_item_count(m);
  assert_true(n > 10);
  assert_int_equal(mnk_model_item_id(m, 0, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, strlen("age") + 1);
  assert_int_equal(mnk_model_item_id(m, 0, id, sizeof id, NULL), MNK_OK);
  assert_string_equal(id, "age");
  assert_int_equal(mnk_model_item_id(m, n, id, sizeof id, NULL), MNK_EINVAL);
  assert_message_has("not below");
  for (k = 0; k < n; ++k) {
    assert_int_equal(mnk_model_item_describe(m, k, &info), MNK_OK);
    assert_non_null(info.name);
    if (strcmp(info.id, "stature") == 0) {
      found_stature = 1;
      assert_string_equal(info.unit, "mm");
      assert_true(info.iso_limit_mm > 0);
    }
  }
  assert_true(found_stature);
  info.version = 2;
  assert_int_equal(mnk_model_item_describe(m, 0, &info), MNK_EVERSION);

  /* ANSUR II women are between 1.4 and 1.9 m tall; 40 of them span a good part of that. */
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_FEMALE, "stature", &lo, &hi), MNK_OK);
  assert_true(lo > 1350 && lo < hi && hi < 1950);
  assert_true(hi - lo > 100);
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_MALE, "stature", NULL, &hi), MNK_OK);
  assert_true(hi > 1700 && hi < 2100);
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_FEMALE, "tail_length", &lo, &hi), MNK_ENOTFOUND);
  assert_message_has("tail_length");
  assert_int_equal(mnk_model_item_range(m, 2, "stature", &lo, &hi), MNK_EINVAL);
  assert_message_has("gender 2");
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_FEMALE, NULL, &lo, &hi), MNK_EINVAL);
  assert_int_equal(mnk_model_item_range(NULL, MNK_GENDER_FEMALE, "stature", &lo, &hi), MNK_EINVAL);

  assert_int_equal(mnk_model_sample_count(m, MNK_GENDER_FEMALE, &females), MNK_OK);
  assert_int_equal(mnk_model_sample_count(m, MNK_GENDER_MALE, &males), MNK_OK);
  /* 40 fitted per gender; the build leaves out bodies the tape cannot measure. */
  assert_true(females >= 30 && females <= 40);
  assert_true(males >= 30 && males <= 40);
  assert_int_equal(mnk_model_sample_count(m, -1, &females), MNK_EINVAL);
  assert_int_equal(mnk_model_sample_count(m, MNK_GENDER_MALE, NULL), MNK_EINVAL);
  mnk_model_free(m);
}

static void a_model_without_shape_is_refused(void **state) {
  const char *path = getenv("MANIKIN_TEST_MODEL");
  mnk_model *m = NULL;
  mnk_synth *s = (mnk_synth *)&m; /* must be reset to NULL */
  (void)state;
  if (!path || !*path) skip();
  assert_int_equal(mnk_model_open(&m, path, NULL), MNK_OK);
  assert_int_equal(mnk_model_has_shape(m), 0);
  assert_int_equal(mnk_model_item_count(m), 0);
  assert_int_equal(mnk_synth_new(&s, m), MNK_EINVAL);
  assert_null(s);
  assert_message_has("no shape model");
  mnk_model_free(m);
}

static void generates_a_closed_body_of_the_requested_stature(void **state) {
  mnk_model *m = open_model();
  mnk_synth *s = NULL;
  mnk_body *b = NULL;
  mnk_mesh *mesh = NULL;
  mnk_mesh_report report = MNK_MESH_REPORT_INIT;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_synth_item items[2];
  mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
  size_t k, n_landmarks, needed = 0;
  int saw_stature = 0, saw_hip = 0;
  (void)state;
  items[0].id = "stature";
  items[0].value = mid_range(m, "stature") + 20;
  items[1].id = "hip_circumference";
  items[1].value = mid_range(m, "hip_circumference");
  req.items = items;
  req.item_count = 2;
  assert_int_equal(mnk_synth_new(&s, m), MNK_OK);
  mnk_model_free(m); /* the synthesizer keeps what it needs */
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_OK);
  assert_int_equal(mnk_body_gender(b), MNK_GENDER_FEMALE);

  assert_int_equal(mnk_body_mesh(&mesh, b), MNK_OK);
  assert_int_equal(mnk_mesh_vertex_count(mesh), 13380);
  assert_int_equal(mnk_mesh_face_count(mesh), 26756);
  assert_int_equal(mnk_mesh_validate(mesh, &report), MNK_OK);
  assert_true(report.is_watertight);
  assert_int_equal(report.genus, 0);
  assert_true(fabs(report.bbox_min[1]) < 1e-6); /* floor at y = 0 */

  assert_true(mnk_body_item_count(b) >= 29);
  for (k = 0; k < mnk_body_item_count(b); ++k) {
    assert_int_equal(mnk_body_item(b, k, &info), MNK_OK);
    if (strcmp(info.id, "stature") == 0) {
      saw_stature = 1;
      assert_int_equal(info.requested, 1);
      assert_true(info.requested_value == items[0].value);
      assert_int_equal(info.status, MNK_ITEM_OK);
      assert_string_equal(info.message, "");
      assert_string_equal(info.unit, "mm");
      if (fabs(info.achieved - info.requested_value) > 5.0)
        fail_msg("stature %.2f mm, requested %.2f mm", info.achieved, info.requested_value);
    } else if (strcmp(info.id, "hip_circumference") == 0) {
      saw_hip = 1;
      assert_int_equal(info.requested, 1);
    } else if (strcmp(info.id, "gender") == 0) {
      assert_int_equal(info.requested, 0);
      assert_true(isnan(info.requested_value));
      assert_int_equal(info.status, MNK_ITEM_NOT_MEASURED);
    } else if (strcmp(info.id, "chest_circumference") == 0) {
      /* Completed, not requested: it has a finite target and a measured value. */
      assert_int_equal(info.requested, 0);
      assert_true(isfinite(info.target));
      assert_true(isfinite(info.achieved));
    }
  }
  assert_true(saw_stature && saw_hip);
  assert_int_equal(mnk_body_item(b, mnk_body_item_count(b), &info), MNK_EINVAL);
  info.version = 0;
  assert_int_equal(mnk_body_item(b, 0, &info), MNK_EVERSION);

  /* The landmarks are the template's, placed on this body as the tape places them. */
  n_landmarks = mnk_body_landmark_count(b);
  assert_true(n_landmarks > 10);
  {
    mnk_template *t = NULL;
    mnk_tape *tape = NULL;
    double *positions = (double *)malloc(3 * n_landmarks * sizeof(double));
    mnk_body_landmark_info li = MNK_BODY_LANDMARK_INFO_INIT;
    mnk_landmark_info ti;
    assert_int_equal(mnk_template_load(&t, shared_dir()), MNK_OK);
    assert_int_equal(mnk_tape_new(&tape, t, NULL), MNK_OK);
    assert_int_equal(mnk_template_landmark_count(t), n_landmarks);
    assert_int_equal(mnk_tape_landmark_positions(tape, mesh, positions, 3 * n_landmarks, &needed), MNK_OK);
    for (k = 0; k < n_landmarks; ++k) {
      assert_int_equal(mnk_body_landmark(b, k, &li), MNK_OK);
      assert_int_equal(mnk_template_landmark(t, k, &ti), MNK_OK);
      assert_string_equal(li.id, ti.id);
      assert_true(fabs(li.position[0] - positions[3 * k]) < 1e-9);
      assert_true(fabs(li.position[1] - positions[3 * k + 1]) < 1e-9);
      assert_true(fabs(li.position[2] - positions[3 * k + 2]) < 1e-9);
    }
    assert_int_equal(mnk_body_landmark(b, n_landmarks, &li), MNK_EINVAL);
    free(positions);
    mnk_tape_free(tape);
    mnk_template_free(t);
  }
  mnk_mesh_free(mesh);
  mnk_body_free(b);
  mnk_synth_free(s);
}

/* Generates with one item and expects `code` and a message naming `part`. */
static void expect_refused(mnk_synth *s, const char *id, double value, int code, const char *part) {
  mnk_synth_item item;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_body *b = (mnk_body *)s; /* must be reset to NULL */
  item.id = id;
  item.value = value;
  req.items = &item;
  req.item_count = 1;
  assert_int_equal(mnk_synth_generate(&b, s, &req), code);
  assert_null(b);
  assert_message_has(part);
}

static void bad_requests_are_refused_precisely(void **state) {
  mnk_model *m = open_model();
  mnk_synth *s = NULL;
  mnk_body *b = NULL;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  mnk_synth_item twice[2];
  double lo = 0, hi = 0;
  const char *bracket;
  char *end = NULL;
  (void)state;
  assert_int_equal(mnk_synth_new(&s, m), MNK_OK);
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_FEMALE, "stature", &lo, &hi), MNK_OK);

  expect_refused(s, "tail_length", 100, MNK_ENOTFOUND, "'tail_length'");
  expect_refused(s, "stature", NAN, MNK_EINVAL, "'stature'");
  expect_refused(s, "gender", 1, MNK_EINVAL, "'gender'");
  expect_refused(s, "stature", hi + 100, MNK_ERANGE, "stature");
  /* The message gives the range exactly (shortest round-trip numbers). */
  bracket = strchr(mnk_error_last()->message, '[');
  assert_non_null(bracket);
  assert_true(strtod(bracket + 1, &end) == lo);
  assert_true(strncmp(end, ", ", 2) == 0);
  assert_true(strtod(end + 2, NULL) == hi);

  twice[0].id = "stature";
  twice[0].value = lo + 10;
  twice[1].id = "stature";
  twice[1].value = lo + 20;
  req.items = twice;
  req.item_count = 2;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("'stature' is given twice");

  /* Extrapolation widens the range by that fraction. */
  req.item_count = 1;
  twice[0].value = hi + 0.05 * (hi - lo);
  req.extrapolation = 0.1;
  req.refine_iterations = 0;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_OK);
  mnk_body_free(b);
  b = NULL;

  req.gender = 7;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("gender 7");
  req.gender = MNK_GENDER_MALE;
  req.completion = 9;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("completion");
  req.completion = MNK_COMPLETION_LOCAL_AVERAGE;
  req.blend = 2;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("blend is 2");
  req.blend = MNK_BLEND_LINEAR;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_OK); /* a linear blend, local average */
  mnk_body_free(b);
  b = NULL;
  req.refine_iterations = -1;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("refine_iterations");
  req.refine_iterations = 3;
  req.items = NULL;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("items is NULL");
  twice[0].id = NULL;
  req.items = twice;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EINVAL);
  assert_message_has("items[0].id is NULL");
  req.version = 2;
  assert_int_equal(mnk_synth_generate(&b, s, &req), MNK_EVERSION);
  assert_message_has("mnk_synth_request");
  assert_int_equal(mnk_synth_request_init(&req, 2), MNK_EVERSION);
  assert_int_equal(mnk_synth_request_init(&req, MNK_SYNTH_REQUEST_VERSION), MNK_OK);
  assert_int_equal(req.refine_iterations, 3);

  assert_int_equal(mnk_synth_generate(NULL, s, &req), MNK_EINVAL);
  assert_int_equal(mnk_synth_generate(&b, NULL, &req), MNK_EINVAL);
  assert_message_has("synth is NULL");
  assert_int_equal(mnk_synth_generate(&b, s, NULL), MNK_EINVAL);
  assert_message_has("req is NULL");
  assert_int_equal(mnk_synth_new(NULL, m), MNK_EINVAL);
  mnk_synth_free(s);
  s = (mnk_synth *)m; /* must be reset to NULL */
  assert_int_equal(mnk_synth_new(&s, NULL), MNK_EINVAL);
  assert_null(s);
  assert_int_equal(mnk_body_mesh(NULL, b), MNK_EINVAL);
  assert_int_equal(mnk_body_item_count(NULL), 0);
  assert_int_equal(mnk_body_landmark_count(NULL), 0);
  assert_int_equal(mnk_body_gender(NULL), -1);
  mnk_body_free(NULL);
  mnk_synth_free(NULL);
  mnk_model_free(m);
}

static void build_refuses_bad_options(void **state) {
  mnk_model_build_options o = MNK_MODEL_BUILD_OPTIONS_INIT;
  (void)state;
  o.neighbors = 2;
  assert_int_equal(mnk_model_build(shape_model_path(), shared_dir(), "/nonexistent/x.mnk", &o), MNK_EINVAL);
  assert_message_has("neighbors");
  o.version = 5;
  assert_int_equal(mnk_model_build(shape_model_path(), shared_dir(), "/nonexistent/x.mnk", &o), MNK_EVERSION);
  assert_int_equal(mnk_model_build(NULL, shared_dir(), "x.mnk", NULL), MNK_EINVAL);
  assert_message_has("population_path");
  /* An output folder that does not exist is refused before the build starts. */
  assert_int_equal(mnk_model_build(shape_model_path(), shared_dir(), "/nonexistent/x.mnk", NULL), MNK_EIO);
  assert_message_has("/nonexistent/x.mnk");
  /* A model file is no population file (found before anything is written). */
  assert_int_equal(mnk_model_build(shape_model_path(), shared_dir(), "x.mnk", NULL), MNK_EFORMAT);
  assert_int_equal(mnk_model_build_options_init(&o, MNK_MODEL_BUILD_OPTIONS_VERSION), MNK_OK);
  assert_int_equal(o.version, MNK_MODEL_BUILD_OPTIONS_VERSION);
  assert_null(o.progress);
}

static void info_inits_check_versions(void **state) {
  mnk_model_item_info mi;
  mnk_body_item_info bi;
  mnk_body_landmark_info li;
  (void)state;
  assert_int_equal(mnk_model_item_info_init(&mi, MNK_MODEL_ITEM_INFO_VERSION), MNK_OK);
  assert_int_equal(mi.version, MNK_MODEL_ITEM_INFO_VERSION);
  assert_null(mi.id);
  assert_int_equal(mnk_body_item_info_init(&bi, MNK_BODY_ITEM_INFO_VERSION), MNK_OK);
  assert_int_equal(bi.version, MNK_BODY_ITEM_INFO_VERSION);
  assert_int_equal(mnk_body_landmark_info_init(&li, MNK_BODY_LANDMARK_INFO_VERSION), MNK_OK);
  assert_int_equal(li.version, MNK_BODY_LANDMARK_INFO_VERSION);
  assert_int_equal(mnk_model_item_info_init(&mi, 0), MNK_EVERSION);
  assert_int_equal(mnk_body_item_info_init(&bi, 2), MNK_EVERSION);
  assert_message_has("mnk_body_item_info");
  assert_int_equal(mnk_body_landmark_info_init(&li, 2), MNK_EVERSION);
  assert_int_equal(mnk_body_landmark_info_init(NULL, 1), MNK_EINVAL);
  assert_int_equal(mnk_model_build_options_init(NULL, 1), MNK_EINVAL);
}

/* Determinism: eight threads, each with its own synthesizer on one shared model, make
 * bit-identical bodies. */
#define THREADS 8
struct worker {
  const mnk_model *model;
  double stature;
  double *vertices; /* 13380 x 3 */
  int status;
};

static void *generate_on_thread(void *arg) {
  struct worker *w = (struct worker *)arg;
  mnk_synth *s = NULL;
  mnk_body *b = NULL;
  mnk_mesh *mesh = NULL;
  mnk_synth_item item;
  mnk_synth_request req = MNK_SYNTH_REQUEST_INIT;
  item.id = "stature";
  item.value = w->stature;
  req.gender = MNK_GENDER_MALE;
  req.items = &item;
  req.item_count = 1;
  w->status = mnk_synth_new(&s, w->model);
  if (w->status == MNK_OK) w->status = mnk_synth_generate(&b, s, &req);
  if (w->status == MNK_OK) w->status = mnk_body_mesh(&mesh, b);
  if (w->status == MNK_OK) w->status = mnk_mesh_vertices(mesh, w->vertices, 3 * 13380, NULL);
  mnk_mesh_free(mesh);
  mnk_body_free(b);
  mnk_synth_free(s);
  return NULL;
}

static void threads_make_identical_bodies(void **state) {
  mnk_model *m = open_model();
  pthread_t threads[THREADS];
  struct worker workers[THREADS];
  double lo = 0, hi = 0;
  int t;
  (void)state;
  assert_int_equal(mnk_model_item_range(m, MNK_GENDER_MALE, "stature", &lo, &hi), MNK_OK);
  for (t = 0; t < THREADS; ++t) {
    workers[t].model = m;
    workers[t].stature = 0.4 * lo + 0.6 * hi;
    workers[t].vertices = (double *)calloc(3 * 13380, sizeof(double));
    workers[t].status = MNK_ERROR;
    assert_int_equal(pthread_create(&threads[t], NULL, generate_on_thread, &workers[t]), 0);
  }
  for (t = 0; t < THREADS; ++t) assert_int_equal(pthread_join(threads[t], NULL), 0);
  for (t = 0; t < THREADS; ++t) {
    assert_int_equal(workers[t].status, MNK_OK);
    assert_memory_equal(workers[t].vertices, workers[0].vertices, 3 * 13380 * sizeof(double));
  }
  for (t = 0; t < THREADS; ++t) free(workers[t].vertices);
  mnk_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(queries_describe_the_shape_model),
      cmocka_unit_test(a_model_without_shape_is_refused),
      cmocka_unit_test(generates_a_closed_body_of_the_requested_stature),
      cmocka_unit_test(bad_requests_are_refused_precisely),
      cmocka_unit_test(build_refuses_bad_options),
      cmocka_unit_test(info_inits_check_versions),
      cmocka_unit_test(threads_make_identical_bodies),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
