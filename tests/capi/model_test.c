/* The model part of the C API as a C host uses it: open, queries, and one model shared by
 * several threads (the header promises that an mnk_model is immutable and shareable). */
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

static const char *model_path(void) {
  const char *p = getenv("MANIKIN_TEST_MODEL");
  return p && *p ? p : "small-test-model.mnk";
}

static void opens_and_lists(void **state) {
  mnk_model *m = NULL;
  uint32_t major = 0, minor = 0;
  size_t needed = 0;
  char name[64];
  (void)state;
  assert_int_equal(mnk_model_open(&m, model_path(), NULL), MNK_OK);
  assert_int_equal(mnk_model_format_version(m, &major, &minor), MNK_OK);
  assert_int_equal(major, 1);
  assert_int_equal(mnk_model_section_count(m), 9);
  assert_int_equal(mnk_model_section_name(m, 0, NULL, 0, &needed), MNK_EBUFS);
  assert_int_equal(needed, strlen("template.vertices") + 1);
  assert_int_equal(mnk_model_section_name(m, 0, name, sizeof name, NULL), MNK_OK);
  assert_string_equal(name, "template.vertices");
  assert_int_equal(mnk_model_provenance_value(m, "build.k", name, sizeof name, NULL), MNK_OK);
  assert_string_equal(name, "500");
  mnk_model_free(m);
}

static void open_refuses_a_directory(void **state) {
  mnk_model *m = NULL;
  (void)state;
  assert_int_equal(mnk_model_open(&m, "/", NULL), MNK_EIO);
  assert_null(m);
  assert_non_null(strstr(mnk_error_last()->message, "mnk_model_open"));
}

struct worker {
  const mnk_model *model;
  int failures;
};

static void *query_repeatedly(void *arg) {
  struct worker *w = (struct worker *)arg;
  char buf[128];
  size_t i, round;
  for (round = 0; round < 200; ++round) {
    size_t n = mnk_model_section_count(w->model);
    if (n != 9) ++w->failures;
    for (i = 0; i < n; ++i)
      if (mnk_model_section_name(w->model, i, buf, sizeof buf, NULL) != MNK_OK) ++w->failures;
    for (i = 0; i < mnk_model_provenance_count(w->model); ++i)
      if (mnk_model_provenance_key(w->model, i, buf, sizeof buf, NULL) != MNK_OK) ++w->failures;
    if (mnk_model_verify(w->model) != MNK_OK) ++w->failures;
  }
  return NULL;
}

static void one_model_serves_many_threads(void **state) {
  mnk_model_options o = MNK_MODEL_OPTIONS_INIT;
  mnk_model *m = NULL;
  pthread_t threads[4];
  struct worker workers[4];
  int t;
  (void)state;
  o.verify = MNK_MODEL_VERIFY_ON_ACCESS; /* the threads race to verify the sections first */
  assert_int_equal(mnk_model_open(&m, model_path(), &o), MNK_OK);
  for (t = 0; t < 4; ++t) {
    workers[t].model = m;
    workers[t].failures = 0;
    assert_int_equal(pthread_create(&threads[t], NULL, query_repeatedly, &workers[t]), 0);
  }
  for (t = 0; t < 4; ++t) {
    assert_int_equal(pthread_join(threads[t], NULL), 0);
    assert_int_equal(workers[t].failures, 0);
  }
  mnk_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(opens_and_lists),
      cmocka_unit_test(open_refuses_a_directory),
      cmocka_unit_test(one_model_serves_many_threads),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
