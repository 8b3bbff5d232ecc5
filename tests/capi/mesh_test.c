/* The mesh part of the C API: creation, buffers, files, validation. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "manikin/manikin.h"

static const double kTetV[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
static const int32_t kTetF[] = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};

static const char *shared_dir(void) {
  const char *env = getenv("MANIKIN_SHARED_DIR");
  return env && *env ? env : MANIKIN_DEFAULT_SHARED_DIR;
}

static void new_validates_arguments(void **state) {
  mnk_mesh *m = NULL;
  int32_t bad[] = {0, 1, 4};
  double nan_v[12];
  (void)state;
  assert_int_equal(mnk_mesh_new(NULL, kTetV, 4, kTetF, 4), MNK_EINVAL);
  assert_int_equal(mnk_mesh_new(&m, NULL, 4, kTetF, 4), MNK_EINVAL);
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, bad, 1), MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "outside [0, 4)"));
  memcpy(nan_v, kTetV, sizeof nan_v);
  nan_v[4] = NAN;
  assert_int_equal(mnk_mesh_new(&m, nan_v, 4, kTetF, 4), MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "non-finite"));
  assert_null(m);
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, kTetF, 4), MNK_OK);
  assert_int_equal(mnk_mesh_vertex_count(m), 4);
  assert_int_equal(mnk_mesh_face_count(m), 4);
  mnk_mesh_free(m);
  mnk_mesh_free(NULL); /* a no-op */
  assert_int_equal(mnk_mesh_vertex_count(NULL), 0);
}

static void buffers_report_needed_size(void **state) {
  mnk_mesh *m = NULL;
  size_t needed = 0;
  double v[12];
  int32_t f[12], labels[4];
  (void)state;
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, kTetF, 4), MNK_OK);
  assert_int_equal(mnk_mesh_vertices(m, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 12);
  assert_int_equal(mnk_error_last()->code, MNK_EBUFS);
  assert_int_equal(mnk_mesh_vertices(m, v, 11, &needed), MNK_EBUFS);
  assert_int_equal(mnk_mesh_vertices(m, v, 12, &needed), MNK_OK);
  assert_memory_equal(v, kTetV, sizeof v);
  assert_int_equal(mnk_mesh_faces(m, f, 12, NULL), MNK_OK);
  assert_memory_equal(f, kTetF, sizeof f);
  assert_int_equal(mnk_mesh_face_labels(m, labels, 4, &needed), MNK_OK);
  assert_int_equal(labels[0], -1);
  assert_int_equal(mnk_mesh_label_count(m), 0);
  assert_int_equal(mnk_mesh_label_name(m, 0, NULL, 0, &needed), MNK_EINVAL);
  mnk_mesh_free(m);
}

static void validate_reports_a_closed_tetrahedron(void **state) {
  mnk_mesh *m = NULL;
  mnk_mesh_report r = MNK_MESH_REPORT_INIT;
  mnk_mesh_report old = MNK_MESH_REPORT_INIT;
  (void)state;
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, kTetF, 4), MNK_OK);
  assert_int_equal(mnk_mesh_validate(m, &r), MNK_OK);
  assert_true(r.is_watertight);
  assert_int_equal(r.genus, 0);
  assert_int_equal(r.edge_count, 6);
  assert_true(r.bbox_max[2] == 1.0);
  old.version = 0;
  assert_int_equal(mnk_mesh_validate(m, &old), MNK_EVERSION);
  mnk_mesh_free(m);
}

static void files_round_trip_and_errors_name_the_file(void **state) {
  mnk_mesh *m = NULL, *back = NULL;
  char path[] = "/tmp/manikin-capi-XXXXXX.obj";
  double v[12];
  int fd;
  (void)state;
  fd = mkstemps(path, 4);
  assert_true(fd >= 0);
  close(fd);
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, kTetF, 4), MNK_OK);
  assert_int_equal(mnk_mesh_write(m, path, NULL), MNK_OK);
  assert_int_equal(mnk_mesh_read(&back, path, NULL), MNK_OK);
  assert_int_equal(mnk_mesh_vertices(back, v, 12, NULL), MNK_OK);
  assert_memory_equal(v, kTetV, sizeof v);
  mnk_mesh_free(back);
  back = NULL;

  assert_int_equal(mnk_mesh_read(&back, "/nonexistent/body.obj", NULL), MNK_EIO);
  assert_non_null(strstr(mnk_error_last()->message, "/nonexistent/body.obj"));
  assert_int_equal(mnk_mesh_write(m, "/tmp/body.dae", NULL), MNK_EFORMAT);
  assert_non_null(strstr(mnk_error_last()->message, ".dae"));

  {
    FILE *f = fopen(path, "w");
    fputs("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", f);
    fclose(f);
  }
  assert_int_equal(mnk_mesh_read(&back, path, NULL), MNK_EPARSE);
  assert_non_null(strstr(mnk_error_last()->message, ":4:"));
  assert_null(back);
  remove(path);
  mnk_mesh_free(m);
}

/* An ASCII STL that ends after a complete facet without 'endsolid' is read, with a warning. */
static void reader_warnings(void **state) {
  mnk_mesh *m = NULL, *copy = NULL;
  char path[] = "/tmp/manikin-capi-XXXXXX.stl";
  char text[256];
  size_t needed = 0;
  int fd;
  FILE *f;
  (void)state;
  fd = mkstemps(path, 4);
  assert_true(fd >= 0);
  close(fd);
  f = fopen(path, "w");
  fputs("solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n", f);
  fclose(f);
  assert_int_equal(mnk_mesh_read(&m, path, NULL), MNK_OK);
  assert_int_equal(mnk_mesh_face_count(m), 1);
  assert_int_equal(mnk_mesh_warning_count(m), 1);
  assert_int_equal(mnk_mesh_warning(m, 0, NULL, 0, &needed), MNK_EBUFS);
  assert_true(needed > 1 && needed <= sizeof text);
  assert_int_equal(mnk_mesh_warning(m, 0, text, sizeof text, &needed), MNK_OK);
  assert_non_null(strstr(text, path));
  assert_non_null(strstr(text, "without 'endsolid'"));
  assert_int_equal(mnk_mesh_warning(m, 1, text, sizeof text, &needed), MNK_EINVAL);
  assert_int_equal(mnk_mesh_warning(NULL, 0, text, sizeof text, &needed), MNK_EINVAL);
  assert_int_equal(mnk_mesh_warning_count(NULL), 0);
  assert_int_equal(mnk_mesh_copy(&copy, m), MNK_OK);
  assert_int_equal(mnk_mesh_warning_count(copy), 1);
  mnk_mesh_free(copy);
  mnk_mesh_free(m);
  m = NULL;
  assert_int_equal(mnk_mesh_new(&m, kTetV, 4, kTetF, 4), MNK_OK);
  assert_int_equal(mnk_mesh_warning_count(m), 0);
  mnk_mesh_free(m);
  remove(path);
}

static void makehuman_body_group(void **state) {
  char path[4096];
  mnk_mesh *body = NULL;
  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  mnk_mesh_report r = MNK_MESH_REPORT_INIT;
  char name[64];
  size_t needed = 0, i, found = 0;
  FILE *probe;
  (void)state;
  snprintf(path, sizeof path, "%s/data/makehuman-hm08/base.obj", shared_dir());
  probe = fopen(path, "r");
  if (!probe) {
    skip();
  }
  fclose(probe);
  assert_int_equal(mnk_mesh_read(&body, path, NULL), MNK_OK);
  for (i = 0; i < mnk_mesh_label_count(body); ++i) {
    assert_int_equal(mnk_mesh_label_name(body, i, name, sizeof name, &needed), MNK_OK);
    if (strcmp(name, "body") == 0) found = 1;
  }
  assert_true(found);
  assert_int_equal(mnk_mesh_label_name(body, 0, name, 1, &needed), MNK_EBUFS);
  assert_true(needed > 1);
  mnk_mesh_free(body);

  ro.group = "body";
  assert_int_equal(mnk_mesh_read(&body, path, &ro), MNK_OK);
  assert_int_equal(mnk_mesh_vertex_count(body), 13380);
  assert_int_equal(mnk_mesh_validate(body, &r), MNK_OK);
  assert_true(r.is_watertight);
  assert_int_equal(r.genus, 0);
  mnk_mesh_free(body);
  ro.group = "no-such-group";
  assert_int_equal(mnk_mesh_read(&body, path, &ro), MNK_ENOTFOUND);
  assert_non_null(strstr(mnk_error_last()->message, "no-such-group"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(new_validates_arguments),
      cmocka_unit_test(buffers_report_needed_size),
      cmocka_unit_test(validate_reports_a_closed_tetrahedron),
      cmocka_unit_test(files_round_trip_and_errors_name_the_file),
      cmocka_unit_test(reader_warnings),
      cmocka_unit_test(makehuman_body_group),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
