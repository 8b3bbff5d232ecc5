/* The spectrum part of the C API, as a host uses it through the shared library. */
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

static mnk_mesh *read_body(void) {
  char path[4096];
  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  mnk_mesh *body = NULL;
  snprintf(path, sizeof path, "%s/data/makehuman-hm08/base.obj", shared_dir());
  ro.group = "body";
  assert_int_equal(mnk_mesh_read(&body, path, &ro), MNK_OK);
  return body;
}

static void body_spectrum_is_normalized_and_scale_free(void **state) {
  mnk_mesh *body = read_body(), *big = NULL;
  mnk_spectrum_options o;
  double raw[22], lambda[20], lambda_big[20], *v = NULL;
  int32_t *f = NULL;
  size_t needed = 0, nv = 0, nf = 0, i;
  double diff = 0, norm = 0;
  (void)state;
  assert_int_equal(mnk_spectrum_options_init(&o, MNK_SPECTRUM_OPTIONS_VERSION), MNK_OK);
  o.k = 20;
  assert_int_equal(mnk_mesh_spectrum(body, &o, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, 20);
  assert_int_equal(mnk_mesh_spectrum(body, &o, lambda, 20, &needed), MNK_OK);
  o.raw = 1;
  assert_int_equal(mnk_mesh_spectrum(body, &o, raw, 20, &needed), MNK_EBUFS);
  assert_int_equal(needed, 22);
  assert_int_equal(mnk_mesh_spectrum(body, &o, raw, 22, &needed), MNK_OK);
  assert_true(fabs(raw[0]) < 1e-9 * raw[1]);
  for (i = 0; i < 20; ++i) assert_true(fabs(lambda[i] - raw[i + 2] / raw[1]) <= 1e-9 * lambda[i]);
  for (i = 1; i < 20; ++i) assert_true(lambda[i] >= lambda[i - 1]);

  /* The same body twice as large: the normalized MDS does not change. */
  nv = mnk_mesh_vertex_count(body);
  nf = mnk_mesh_face_count(body);
  v = malloc(3 * nv * sizeof *v);
  f = malloc(3 * nf * sizeof *f);
  assert_int_equal(mnk_mesh_vertices(body, v, 3 * nv, NULL), MNK_OK);
  assert_int_equal(mnk_mesh_faces(body, f, 3 * nf, NULL), MNK_OK);
  for (i = 0; i < 3 * nv; ++i) v[i] *= 2.0;
  assert_int_equal(mnk_mesh_new(&big, v, nv, f, nf), MNK_OK);
  o.raw = 0;
  assert_int_equal(mnk_mesh_spectrum(big, &o, lambda_big, 20, &needed), MNK_OK);
  for (i = 0; i < 20; ++i) {
    diff += (lambda[i] - lambda_big[i]) * (lambda[i] - lambda_big[i]);
    norm += lambda[i] * lambda[i];
  }
  assert_true(sqrt(diff / norm) < 1e-10);
  free(v);
  free(f);
  mnk_mesh_free(big);
  mnk_mesh_free(body);
}

static void errors_are_status_codes_with_messages(void **state) {
  /* Two disjoint triangles: two components, no normalized spectrum. */
  static const double v[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0};
  static const int32_t f[] = {0, 1, 2, 3, 4, 5};
  mnk_mesh *m = NULL, *body = read_body();
  mnk_spectrum_options o = MNK_SPECTRUM_OPTIONS_INIT;
  double buf[8];
  (void)state;
  assert_int_equal(mnk_mesh_new(&m, v, 6, f, 2), MNK_OK);
  o.k = 4;
  assert_int_equal(mnk_mesh_spectrum(m, &o, buf, 8, NULL), MNK_ERANGE); /* k + 2 >= 6 vertices */
  o.k = 1;
  assert_int_equal(mnk_mesh_spectrum(m, &o, buf, 8, NULL), MNK_EMESH);
  assert_non_null(strstr(mnk_error_last()->message, "connected components"));
  o.k = 20000;
  assert_int_equal(mnk_mesh_spectrum(body, &o, NULL, 0, NULL), MNK_EBUFS); /* size first, no work */
  {
    double *big = malloc(20000 * sizeof *big);
    assert_int_equal(mnk_mesh_spectrum(body, &o, big, 20000, NULL), MNK_ERANGE);
    assert_non_null(strstr(mnk_error_last()->message, "13380 vertices"));
    free(big);
  }
  o = (mnk_spectrum_options)MNK_SPECTRUM_OPTIONS_INIT;
  o.kind = 2;
  assert_int_equal(mnk_mesh_spectrum(body, &o, buf, 8, NULL), MNK_EINVAL);
  assert_int_equal(mnk_mesh_spectrum(NULL, NULL, buf, 8, NULL), MNK_EINVAL);
  mnk_mesh_free(m);
  mnk_mesh_free(body);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(body_spectrum_is_normalized_and_scale_free),
      cmocka_unit_test(errors_are_status_codes_with_messages),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
