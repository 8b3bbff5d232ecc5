/* The population part of the C API: options, argument checks, a one-subject build with
 * progress and cancellation, resume, and the fit report. */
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

static const char *shared_dir(void) {
  const char *env = getenv("MANIKIN_SHARED_DIR");
  return env && *env ? env : MANIKIN_DEFAULT_SHARED_DIR;
}

static void options_init_and_bad_arguments(void **state) {
  mnk_population_options o;
  mnk_population_summary s;
  (void)state;
  assert_int_equal(mnk_population_options_init(&o, MNK_POPULATION_OPTIONS_VERSION), MNK_OK);
  assert_int_equal(o.split, MNK_SPLIT_ALL);
  assert_int_equal(o.threads, 2);
  assert_int_equal(o.resume, 1);
  assert_int_equal(o.adjust, 0);
  assert_int_equal(mnk_population_options_init(&o, 99), MNK_EVERSION);
  {
    /* A caller of version 1 has no `adjust`: init writes nothing past the fields it has. */
    mnk_population_options v1;
    memset(&v1, 0x5a, sizeof v1);
    assert_int_equal(mnk_population_options_init(&v1, 1), MNK_OK);
    assert_int_equal(v1.version, 1);
    assert_int_equal(v1.threads, 2);
    assert_int_equal(v1.adjust, 0x5a5a5a5a);
  }
  assert_int_equal(mnk_population_options_init(NULL, 1), MNK_EINVAL);
  assert_true(mnk_population_default_density(0) > 0.9 && mnk_population_default_density(0) < 1.3);
  assert_true(mnk_population_default_density(1) > mnk_population_default_density(0));
  assert_int_equal(mnk_population_build(&s, NULL, "/tmp/x.mnkp", NULL), MNK_EINVAL);
  assert_int_equal(mnk_population_build(&s, shared_dir(), NULL, NULL), MNK_EINVAL);
  mnk_population_options_init(&o, MNK_POPULATION_OPTIONS_VERSION);
  o.split = 7;
  assert_int_equal(mnk_population_build(&s, shared_dir(), "/tmp/x.mnkp", &o), MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "MNK_SPLIT"));
  o.split = MNK_SPLIT_ALL;
  o.threads = 0;
  assert_int_equal(mnk_population_build(&s, shared_dir(), "/tmp/x.mnkp", &o), MNK_EINVAL);
  o.threads = 1;
  o.density_kg_per_litre = 3.0;
  assert_int_equal(mnk_population_build(&s, shared_dir(), "/tmp/x.mnkp", &o), MNK_EINVAL);
  assert_int_equal(mnk_population_build(&s, "/nonexistent", "/tmp/x.mnkp", NULL), MNK_ENOTFOUND);
  assert_int_equal(mnk_population_report(NULL, NULL, NULL), MNK_EINVAL);
  assert_int_equal(mnk_population_report("/nonexistent.mnkp", NULL, NULL), MNK_EIO);
}

static int stop_at_once(const char *stage, uint64_t done, uint64_t total, void *payload) {
  (void)done;
  (void)total;
  assert_string_equal(stage, "population");
  ++*(int *)payload;
  return 1;
}

static int count_calls(const char *stage, uint64_t done, uint64_t total, void *payload) {
  (void)stage;
  assert_true(done <= total);
  ++*(int *)payload;
  return 0;
}

static void build_cancel_resume_report(void **state) {
  char path[64], csv[80], md[80];
  mnk_population_options o;
  mnk_population_summary s;
  int calls = 0;
  FILE *f;
  char text[4096];
  size_t n;
  (void)state;
  snprintf(path, sizeof path, "/tmp/mnk_capi_pop_%d.mnkp", (int)getpid());
  snprintf(csv, sizeof csv, "%s.csv", path);
  snprintf(md, sizeof md, "%s.md", path);
  mnk_population_options_init(&o, MNK_POPULATION_OPTIONS_VERSION);
  o.split = MNK_SPLIT_TEST;
  o.limit = 1;
  o.threads = 1;
  o.resume = 0;
  o.progress = stop_at_once;
  o.payload = &calls;
  assert_int_equal(mnk_population_build(&s, shared_dir(), path, &o), MNK_ECANCELLED);
  assert_int_equal(calls, 1);
  assert_int_equal(s.fitted, 0);

  o.resume = 1;
  o.progress = count_calls;
  calls = 0;
  assert_int_equal(mnk_population_build(&s, shared_dir(), path, &o), MNK_OK);
  assert_int_equal(s.total, 1);
  assert_int_equal(s.fitted, 1);
  assert_int_equal(calls, 2); /* the start, and the one subject */
  assert_int_equal(mnk_population_build(&s, shared_dir(), path, &o), MNK_OK);
  assert_int_equal(s.skipped, 1);
  assert_int_equal(s.fitted, 0);

  assert_int_equal(mnk_population_report(path, csv, md), MNK_OK);
  f = fopen(csv, "r");
  assert_non_null(f);
  n = fread(text, 1, sizeof text - 1, f);
  text[n] = 0;
  fclose(f);
  assert_non_null(strstr(text, "item,unit,iso_class,iso_limit,split,n,mean_abs"));
  assert_non_null(strstr(text, "\nstature,mm,height,4,test,1,"));
  remove(path);
  remove(csv);
  remove(md);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(options_init_and_bad_arguments),
      cmocka_unit_test(build_cancel_resume_report),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
