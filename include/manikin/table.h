/*
 * manikin: CSV tables, read with the reader the library uses for its own tables (the ANSUR II
 * files), so that a host's people file (one row per body to make, as `manikin generate --batch`
 * reads it) follows the same rules: RFC 4180 (fields separated by commas, records by CRLF, LF or
 * CR; a field in double quotes may hold commas, line breaks and doubled quotes ""), blank lines
 * skipped, unquoted fields kept as they are (spaces included), bytes passed through.
 *
 * A table is immutable once read and may be shared by any number of threads.
 */
#ifndef MANIKIN_TABLE_H
#define MANIKIN_TABLE_H

#include "manikin/common.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct mnk_table mnk_table;

/* Reads the CSV file at `path` whole. MNK_EIO when it cannot be read; MNK_EPARSE
 * "path:line:column: ..." on broken quoting (a quote inside an unquoted field, text after a
 * closing quote, a quoted field that never ends). An empty file is a table of 0 records. */
MNK_API int mnk_table_read(mnk_table **out, const char *path);

/* The same over `size` bytes in memory; `name` (may be NULL) starts the error messages. */
MNK_API int mnk_table_parse(mnk_table **out, const char *bytes, size_t size, const char *name);

MNK_API void mnk_table_free(mnk_table *table);

/* Records in file order, the header (if the file has one) being record 0. */
MNK_API size_t mnk_table_record_count(const mnk_table *table);

/* Fields of one record (records may differ in length); 0 for a NULL table or a record past the end. */
MNK_API size_t mnk_table_field_count(const mnk_table *table, size_t record);

/* A field's text, NUL-terminated (a field holding a NUL byte ends there), borrowed from the
 * table; NULL for a record or field past the end. */
MNK_API const char *mnk_table_field(const mnk_table *table, size_t record, size_t field);

/* The 1-based line a record starts on and the 1-based character column a field starts at,
 * for messages; 0 past the end. */
MNK_API uint64_t mnk_table_line(const mnk_table *table, size_t record);
MNK_API uint64_t mnk_table_column(const mnk_table *table, size_t record, size_t field);

#ifdef __cplusplus
}
#endif

#endif /* MANIKIN_TABLE_H */
