// C API of the CSV reader (include/manikin/table.h).
#include <memory>
#include <string>
#include <vector>

#include "capi/guard.h"
#include "io/csv_reader.h"
#include "io/mesh_io.h"
#include "manikin/table.h"

using mnk::capi::guard;
using mnk::capi::require;

struct mnk_table {
  std::vector<mnk::io::CsvRecord> records;
};

namespace {

const mnk::io::CsvRecord* record_at(const mnk_table* t, size_t record) {
  return t && record < t->records.size() ? &t->records[record] : nullptr;
}

void make_table(mnk_table** out, std::string_view bytes, const std::string& name) {
  auto table = std::make_unique<mnk_table>();
  table->records = mnk::io::parse_csv(bytes, name);
  *out = table.release();
}

}  // namespace

extern "C" {

int mnk_table_read(mnk_table** out, const char* path) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    require(path, "path");
    make_table(out, mnk::io::read_file_bytes(path), path);
  });
}

int mnk_table_parse(mnk_table** out, const char* bytes, size_t size, const char* name) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    if (size) require(bytes, "bytes");
    make_table(out, std::string_view(bytes ? bytes : "", size), name ? name : "table");
  });
}

void mnk_table_free(mnk_table* table) { delete table; }

size_t mnk_table_record_count(const mnk_table* table) { return table ? table->records.size() : 0; }

size_t mnk_table_field_count(const mnk_table* table, size_t record) {
  const auto* r = record_at(table, record);
  return r ? r->fields.size() : 0;
}

const char* mnk_table_field(const mnk_table* table, size_t record, size_t field) {
  const auto* r = record_at(table, record);
  return r && field < r->fields.size() ? r->fields[field].c_str() : nullptr;
}

uint64_t mnk_table_line(const mnk_table* table, size_t record) {
  const auto* r = record_at(table, record);
  return r ? r->line : 0;
}

uint64_t mnk_table_column(const mnk_table* table, size_t record, size_t field) {
  const auto* r = record_at(table, record);
  return r && field < r->columns.size() ? r->columns[field] : 0;
}

}  // extern "C"
