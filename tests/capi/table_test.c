/* The CSV table part of the C API (manikin/table.h), as a host uses it through the shared library. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "manikin/manikin.h"

static void quoted_fields_lines_and_columns(void **state) {
  const char csv[] = "gender,stature,note\r\n\"female\",1640,\"tall, \"\"slim\"\"\"\r\n\r\nmale,,\"two\nlines\"\r\n";
  mnk_table *t = NULL;
  (void)state;
  assert_int_equal(mnk_table_parse(&t, csv, sizeof csv - 1, "people.csv"), MNK_OK);
  assert_int_equal(mnk_table_record_count(t), 3);
  assert_int_equal(mnk_table_field_count(t, 1), 3);
  assert_string_equal(mnk_table_field(t, 1, 0), "female");
  assert_string_equal(mnk_table_field(t, 1, 2), "tall, \"slim\"");
  assert_string_equal(mnk_table_field(t, 2, 1), "");
  assert_string_equal(mnk_table_field(t, 2, 2), "two\nlines");
  assert_int_equal(mnk_table_line(t, 2), 4);        /* after the blank line */
  assert_int_equal(mnk_table_column(t, 1, 1), 10);  /* 1640 starts at column 10 */
  /* Past the end: NULL and 0, never a crash. */
  assert_null(mnk_table_field(t, 1, 3));
  assert_null(mnk_table_field(t, 3, 0));
  assert_int_equal(mnk_table_field_count(t, 9), 0);
  assert_int_equal(mnk_table_line(t, 9), 0);
  assert_int_equal(mnk_table_column(t, 1, 9), 0);
  mnk_table_free(t);
  mnk_table_free(NULL);
  assert_int_equal(mnk_table_record_count(NULL), 0);
}

static void errors_are_status_codes_with_messages(void **state) {
  mnk_table *t = (mnk_table *)&t;
  (void)state;
  assert_int_equal(mnk_table_parse(&t, "a,b\nc,\"d", 8, "people.csv"), MNK_EPARSE);
  assert_null(t);
  assert_non_null(strstr(mnk_error_last()->message, "people.csv:2:3: the quoted field never ends"));
  assert_int_equal(mnk_table_parse(&t, "a,b\"c", 5, NULL), MNK_EPARSE);
  assert_non_null(strstr(mnk_error_last()->message, "table:1:4: a quote inside an unquoted field"));
  assert_int_equal(mnk_table_read(&t, "/no/such/people.csv"), MNK_EIO);
  assert_non_null(strstr(mnk_error_last()->message, "/no/such/people.csv"));
  assert_int_equal(mnk_table_read(NULL, "x.csv"), MNK_EINVAL);
  assert_int_equal(mnk_table_parse(&t, NULL, 3, NULL), MNK_EINVAL);
  assert_int_equal(mnk_table_parse(&t, NULL, 0, NULL), MNK_OK); /* empty: no records */
  assert_int_equal(mnk_table_record_count(t), 0);
  mnk_table_free(t);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(quoted_fields_lines_and_columns),
      cmocka_unit_test(errors_are_status_codes_with_messages),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
