/* Percentile values, boundary families and population samples through the C API, on the small
 * shape model of shape_model_fixture (40 train bodies per gender). */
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

static mnk_model *open_model(void) {
  const char *p = getenv("MANIKIN_TEST_SHAPE_MODEL");
  mnk_model *m = NULL;
  assert_int_equal(mnk_model_open(&m, p && *p ? p : "small-shape-model.mnk", NULL), MNK_OK);
  return m;
}

static size_t index_of(const mnk_model *m, const char *id) {
  size_t k;
  char buf[64];
  for (k = 0; k < mnk_model_item_count(m); ++k) {
    mnk_model_item_id(m, k, buf, sizeof buf, NULL);
    if (strcmp(buf, id) == 0) return k;
  }
  fail_msg("no item %s", id);
  return 0;
}

static void gaussian_and_percentiles(void **state) {
  mnk_model *m = open_model();
  size_t p = 0, s = index_of(m, "stature");
  double *mean, *cov, v5 = 0, v50 = 0, v95 = 0;
  (void)state;
  assert_int_equal(mnk_model_size_gaussian(m, MNK_GENDER_MALE, NULL, 0, NULL, 0, &p), MNK_OK);
  assert_int_equal(p, mnk_model_item_count(m));
  mean = malloc(p * sizeof *mean);
  cov = malloc(p * p * sizeof *cov);
  assert_int_equal(mnk_model_size_gaussian(m, MNK_GENDER_MALE, mean, p, cov, p * p - 1, NULL), MNK_EBUFS);
  assert_int_equal(mnk_model_size_gaussian(m, MNK_GENDER_MALE, mean, p, cov, p * p, NULL), MNK_OK);
  assert_int_equal(mnk_percentile_value(m, MNK_GENDER_MALE, "stature", 5, &v5), MNK_OK);
  assert_int_equal(mnk_percentile_value(m, MNK_GENDER_MALE, "stature", 50, &v50), MNK_OK);
  assert_int_equal(mnk_percentile_value(m, MNK_GENDER_MALE, "stature", 95, &v95), MNK_OK);
  assert_true(fabs(v50 - mean[s]) < 1e-9);
  assert_true(fabs(v95 - mean[s] - 1.6448536269514722 * sqrt(cov[s * p + s])) < 1e-6);
  assert_true(fabs((v95 - v50) - (v50 - v5)) < 1e-6);
  assert_int_equal(mnk_percentile_value(m, MNK_GENDER_MALE, "stature", 100, &v5), MNK_EINVAL);
  assert_int_equal(mnk_percentile_value(m, MNK_GENDER_MALE, "nope", 50, &v5), MNK_ENOTFOUND);
  assert_int_equal(mnk_percentile_value(m, 7, "stature", 50, &v5), MNK_EINVAL);
  free(mean);
  free(cov);
  mnk_model_free(m);
}

static void boundary_points(void **state) {
  mnk_model *m = open_model();
  const char *key[] = {"stature", "weight"};
  mnk_boundary_options o;
  size_t needed = 0;
  double pts[16], radius = 0;
  (void)state;
  assert_int_equal(mnk_boundary_options_init(&o, MNK_BOUNDARY_OPTIONS_VERSION), MNK_OK);
  o.items = key;
  o.item_count = 2;
  o.accommodation = 0.9;
  assert_int_equal(mnk_boundary_family(m, &o, NULL, 0, &needed, &radius), MNK_EBUFS);
  assert_int_equal(needed, 4 * 2);
  o.diagonals = 1;
  assert_int_equal(mnk_boundary_family(m, &o, pts, 16, &needed, &radius), MNK_OK);
  assert_int_equal(needed, 8 * 2);
  {
    /* Every point on the ellipsoid of the model's stature-weight Gaussian with radius c
     * (calibrated on the model's people: near the chi-square -2 ln(1 - a), not equal to it). */
    size_t p = mnk_model_item_count(m), s = index_of(m, "stature"), w = index_of(m, "weight"), i;
    double *mean = malloc(p * sizeof *mean), *cov = malloc(p * p * sizeof *cov);
    double a, b, c, det;
    assert_int_equal(mnk_model_size_gaussian(m, MNK_GENDER_FEMALE, mean, p, cov, p * p, NULL), MNK_OK);
    a = cov[s * p + s];
    b = cov[s * p + w];
    c = cov[w * p + w];
    det = a * c - b * b;
    for (i = 0; i < 8; ++i) {
      const double x = pts[2 * i] - mean[s], y = pts[2 * i + 1] - mean[w];
      const double d2 = (c * x * x - 2 * b * x * y + a * y * y) / det;
      assert_true(fabs(d2 - radius * radius) < 1e-6 * radius * radius);
    }
    assert_true(radius > 0.7 * sqrt(-2 * log(0.1)) && radius < 1.5 * sqrt(-2 * log(0.1)));
    free(mean);
    free(cov);
  }
  /* The small model's 40 women cannot calibrate 99% (it needs 99 people). */
  o.accommodation = 0.99;
  assert_int_equal(mnk_boundary_family(m, &o, pts, 16, &needed, &radius), MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "needs at least 99 people"));
  o.accommodation = 1.5;
  assert_int_equal(mnk_boundary_family(m, &o, pts, 16, &needed, &radius), MNK_EINVAL);
  o.accommodation = 0.9;
  key[1] = "nope";
  assert_int_equal(mnk_boundary_family(m, &o, pts, 16, &needed, &radius), MNK_ENOTFOUND);
  mnk_model_free(m);
}

static void samples_are_reproducible_and_conditioned(void **state) {
  mnk_model *m = open_model();
  mnk_sample_options o = MNK_SAMPLE_OPTIONS_INIT;
  mnk_synth_item given = {"stature", 1700.0};
  size_t p = mnk_model_item_count(m), needed = 0, i, s = index_of(m, "stature"), rejected = 0;
  double *a = malloc(50 * p * sizeof *a), *b = malloc(50 * p * sizeof *b);
  (void)state;
  o.count = 50;
  o.seed = 3;
  assert_int_equal(mnk_sample_sizes(m, &o, NULL, 0, &needed, NULL), MNK_EBUFS);
  assert_int_equal(needed, 50 * p);
  assert_int_equal(mnk_sample_sizes(m, &o, a, 50 * p, NULL, &rejected), MNK_OK);
  assert_int_equal(mnk_sample_sizes(m, &o, b, 50 * p, NULL, NULL), MNK_OK);
  assert_memory_equal(a, b, 50 * p * sizeof *a);
  o.given = &given;
  o.given_count = 1;
  assert_int_equal(mnk_sample_sizes(m, &o, a, 50 * p, NULL, NULL), MNK_OK);
  for (i = 0; i < 50; ++i) assert_true(a[i * p + s] == 1700.0);
  o.count = 0;
  assert_int_equal(mnk_sample_sizes(m, &o, a, 50 * p, NULL, NULL), MNK_EINVAL);
  free(a);
  free(b);
  mnk_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(gaussian_and_percentiles),
      cmocka_unit_test(boundary_points),
      cmocka_unit_test(samples_are_reproducible_and_conditioned),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
