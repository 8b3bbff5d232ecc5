// The project's one CSV reader (RFC 4180), for the ANSUR II tables, split.csv, the people
// files of `manikin generate --batch` (through mnk_table_read) and the scan landmark files. Fields are separated by commas
// and records by CRLF, LF or a lone CR; a field in double quotes may hold commas, line breaks and
// doubled quotes (""). Unquoted fields are kept as they are (spaces included, RFC 4180); blank
// lines are skipped. Bytes are passed through (ANSUR II is Latin-1).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace mnk::io {

struct CsvRecord {
  std::vector<std::string> fields;
  std::vector<std::size_t> columns;  // 1-based character column where each field starts
  std::size_t line = 0;              // 1-based line where the record starts
};

class CsvReader {
 public:
  // `name` (a path) starts every error message. With a `comment` character, a line whose first
  // character other than spaces and tabs is that one is skipped whole (the scan landmark files'
  // '#' lines); the default, '\0', has no comments.
  CsvReader(std::string_view bytes, std::string_view name, char comment = '\0')
      : bytes_(bytes), name_(name), comment_(comment) {}

  // The next record; false at the end. ParseError "name:line:column: ..." on a quote inside an
  // unquoted field, text after a closing quote, or a quoted field that never ends.
  bool next(CsvRecord& record);

  // Throws ParseError "name:line:column: what" for field `field` of `record` (the record's
  // start when `field` is past its end).
  [[noreturn]] void fail(const CsvRecord& record, std::size_t field, const std::string& what) const;
  [[noreturn]] void fail_at(std::size_t line, std::size_t column, const std::string& what) const;

  const std::string& name() const { return name_; }

 private:
  // Reads one record from pos_; true when it is a blank line.
  bool read_record(CsvRecord& record);
  void end_line();  // consumes a line break at pos_ (CRLF, LF or CR)
  bool skip_comment_line();  // at a line's start: skips it when it is a comment

  std::string_view bytes_;
  std::string name_;
  char comment_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t line_start_ = 0;  // offset of the current line's first byte
};

// Every record of `bytes`.
std::vector<CsvRecord> parse_csv(std::string_view bytes, std::string_view name);

}  // namespace mnk::io
