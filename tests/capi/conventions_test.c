/* The conventions every part of the C API follows: versions, status codes, error_last,
 * option structs, thread-local errors. */
#include <pthread.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "manikin/manikin.h"

static void version_matches_header(void **state) {
  (void)state;
  assert_string_equal(mnk_version(), MNK_VERSION_STRING);
  assert_int_equal(mnk_version_number(), MNK_VERSION_NUMBER);
  assert_non_null(strstr(mnk_build_info(), "sparse="));
}

static void status_codes_are_pinned(void **state) {
  (void)state;
  /* Released values never change: these lines are the contract. */
  assert_int_equal(MNK_OK, 0);
  assert_int_equal(MNK_ERROR, -1);
  assert_int_equal(MNK_EINVAL, -2);
  assert_int_equal(MNK_ENOMEM, -3);
  assert_int_equal(MNK_EBUFS, -4);
  assert_int_equal(MNK_EIO, -5);
  assert_int_equal(MNK_EPARSE, -6);
  assert_int_equal(MNK_EFORMAT, -7);
  assert_int_equal(MNK_EMESH, -8);
  assert_int_equal(MNK_ETOPOLOGY, -9);
  assert_int_equal(MNK_ESOLVER, -10);
  assert_int_equal(MNK_ENOCONV, -11);
  assert_int_equal(MNK_ERANGE, -12);
  assert_int_equal(MNK_EVERSION, -13);
  assert_int_equal(MNK_ECORRUPT, -14);
  assert_int_equal(MNK_ENOTFOUND, -15);
  assert_int_equal(MNK_ECANCELLED, -16);
  assert_int_equal(MNK_EINTERNAL, -17);
}

static void strerror_describes_every_code(void **state) {
  int code;
  (void)state;
  for (code = MNK_OK; code >= MNK_EINTERNAL; --code) {
    assert_non_null(mnk_strerror(code));
    assert_string_not_equal(mnk_strerror(code), "unknown status code");
  }
  assert_string_equal(mnk_strerror(-999), "unknown status code");
  assert_string_equal(mnk_strerror(MNK_EBUFS), "buffer too small");
}

static void error_last_is_never_null_and_says_why(void **state) {
  mnk_mesh *mesh = (mnk_mesh *)0x1;
  (void)state;
  mnk_error_clear();
  assert_non_null(mnk_error_last());
  assert_int_equal(mnk_error_last()->code, MNK_OK);
  assert_non_null(mnk_error_last()->message);

  assert_int_equal(mnk_mesh_read(&mesh, NULL, NULL), MNK_EINVAL);
  assert_null(mesh); /* out is cleared on failure */
  assert_int_equal(mnk_error_last()->code, MNK_EINVAL);
  assert_non_null(strstr(mnk_error_last()->message, "mnk_mesh_read"));
  assert_non_null(strstr(mnk_error_last()->message, "path is NULL"));

  /* A later success leaves the last error in place (it describes the last failure). */
  assert_int_equal(mnk_mesh_report_init(&(mnk_mesh_report){0}, MNK_MESH_REPORT_VERSION), MNK_OK);
  assert_int_equal(mnk_error_last()->code, MNK_EINVAL);
}

static void options_init_checks_version(void **state) {
  mnk_read_options ro;
  mnk_write_options wo;
  mnk_read_options from_macro = MNK_READ_OPTIONS_INIT;
  (void)state;
  assert_int_equal(mnk_read_options_init(&ro, MNK_READ_OPTIONS_VERSION), MNK_OK);
  assert_memory_equal(&ro, &from_macro, sizeof ro);
  assert_int_equal(mnk_write_options_init(&wo, MNK_WRITE_OPTIONS_VERSION), MNK_OK);
  assert_int_equal(wo.format, MNK_FORMAT_AUTO);
  assert_int_equal(mnk_read_options_init(&ro, 0), MNK_EVERSION);
  assert_int_equal(mnk_read_options_init(&ro, MNK_READ_OPTIONS_VERSION + 1), MNK_EVERSION);
  assert_non_null(strstr(mnk_error_last()->message, "supports versions 1 to"));
  assert_int_equal(mnk_read_options_init(NULL, 1), MNK_EINVAL);
}

static void unknown_struct_version_is_refused(void **state) {
  mnk_read_options ro = MNK_READ_OPTIONS_INIT;
  mnk_mesh *mesh = NULL;
  (void)state;
  ro.version = 77;
  assert_int_equal(mnk_mesh_read(&mesh, "x.obj", &ro), MNK_EVERSION);
  assert_null(mesh);
}

/* A caller compiled against an older header has an older, shorter struct: _init writes only
 * the fields of the version it is given, never past that version's end. */
static void older_struct_versions_are_written_only_as_far_as_they_reach(void **state) {
  union {
    mnk_tape_options o;
    unsigned char bytes[sizeof(mnk_tape_options)];
  } tape;
  union {
    mnk_eval_options o;
    unsigned char bytes[sizeof(mnk_eval_options)];
  } eval;
  size_t i;
  (void)state;
  memset(tape.bytes, 0xAB, sizeof tape.bytes);
  assert_int_equal(mnk_tape_options_init(&tape.o, 1), MNK_OK);
  assert_int_equal(tape.o.version, 1);
  assert_true(tape.o.density_kg_per_l == 1.0);
  for (i = offsetof(mnk_tape_options, table); i < sizeof tape.bytes; ++i) assert_int_equal(tape.bytes[i], 0xAB);
  assert_int_equal(mnk_tape_options_init(&tape.o, 2), MNK_OK);
  assert_int_equal(tape.o.table, MNK_TAPE_TABLE_THESIS);

  memset(eval.bytes, 0xAB, sizeof eval.bytes);
  assert_int_equal(mnk_eval_options_init(&eval.o, 1), MNK_OK);
  assert_int_equal(eval.o.pca_rank, 40);
  for (i = offsetof(mnk_eval_options, model_path); i < sizeof eval.bytes; ++i) assert_int_equal(eval.bytes[i], 0xAB);
}

static void *fail_on_other_thread(void *arg) {
  mnk_mesh *mesh = NULL;
  (void)arg;
  mnk_mesh_read(&mesh, "/nonexistent/other-thread.obj", NULL);
  return NULL;
}

static void errors_are_thread_local(void **state) {
  pthread_t t;
  (void)state;
  mnk_error_clear();
  assert_int_equal(pthread_create(&t, NULL, fail_on_other_thread, NULL), 0);
  assert_int_equal(pthread_join(t, NULL), 0);
  assert_int_equal(mnk_error_last()->code, MNK_OK);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(version_matches_header),
      cmocka_unit_test(status_codes_are_pinned),
      cmocka_unit_test(strerror_describes_every_code),
      cmocka_unit_test(error_last_is_never_null_and_says_why),
      cmocka_unit_test(options_init_checks_version),
      cmocka_unit_test(unknown_struct_version_is_refused),
      cmocka_unit_test(older_struct_versions_are_written_only_as_far_as_they_reach),
      cmocka_unit_test(errors_are_thread_local),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
