// libFuzzer target of the CSV reader (io/csv_reader.h) that mnk_table_read, and so
// `manikin generate --batch`, uses for people files. It may only refuse input with an
// mnk::Error; what it accepts must write back (every field quoted) and read again to the same
// fields, and every record must start on a line and column inside the input.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/csv_reader.h"

namespace {

std::string quoted(const std::vector<mnk::io::CsvRecord>& records) {
  std::string out;
  for (const auto& r : records) {
    for (std::size_t k = 0; k < r.fields.size(); ++k) {
      out += k ? ",\"" : "\"";
      for (char c : r.fields[k]) out += c == '"' ? std::string("\"\"") : std::string(1, c);
      out += '"';
    }
    out += "\r\n";
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<mnk::io::CsvRecord> records;
  try {
    records = mnk::io::parse_csv(bytes, "fuzz.csv");
  } catch (const mnk::Error&) {
    return 0;
  }
  std::size_t previous_line = 0;
  for (const auto& r : records) {
    if (r.fields.empty() || r.fields.size() != r.columns.size() || r.line <= previous_line || r.line > size + 1)
      std::abort();
    for (std::size_t c : r.columns)
      if (c < 1 || c > size + 1) std::abort();
    previous_line = r.line;
  }
  std::vector<mnk::io::CsvRecord> again;
  try {
    again = mnk::io::parse_csv(quoted(records), "again.csv");
  } catch (const mnk::Error&) {
    std::abort();  // what it wrote it must read
  }
  if (again.size() != records.size()) std::abort();
  for (std::size_t k = 0; k < records.size(); ++k)
    if (again[k].fields != records[k].fields) std::abort();
  return 0;
}
