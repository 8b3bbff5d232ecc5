#include "io/csv_reader.h"

#include "core/error.h"

namespace mnk::io {

namespace {

bool is_line_break(char c) { return c == '\n' || c == '\r'; }

}  // namespace

void CsvReader::end_line() {
  if (bytes_[pos_] == '\r' && pos_ + 1 < bytes_.size() && bytes_[pos_ + 1] == '\n') ++pos_;
  ++pos_;
  ++line_;
  line_start_ = pos_;
}

bool CsvReader::skip_comment_line() {
  if (comment_ == '\0') return false;
  std::size_t at = pos_;
  while (at < bytes_.size() && (bytes_[at] == ' ' || bytes_[at] == '\t')) ++at;
  if (at == bytes_.size() || bytes_[at] != comment_) return false;
  pos_ = at;
  while (pos_ < bytes_.size() && !is_line_break(bytes_[pos_])) ++pos_;
  if (pos_ < bytes_.size()) end_line();
  return true;
}

bool CsvReader::next(CsvRecord& record) {
  while (pos_ < bytes_.size())
    if (!skip_comment_line() && !read_record(record)) return true;
  return false;
}

bool CsvReader::read_record(CsvRecord& record) {
  record.fields.clear();
  record.columns.clear();
  record.line = line_;
  bool any_quoted = false;
  for (;;) {
    const std::size_t line = line_, column = pos_ - line_start_ + 1;
    std::string field;
    if (pos_ < bytes_.size() && bytes_[pos_] == '"') {
      any_quoted = true;
      for (++pos_;;) {
        if (pos_ >= bytes_.size()) fail_at(line, column, "the quoted field never ends (a closing \" is missing)");
        const char c = bytes_[pos_];
        if (c == '"') {
          if (pos_ + 1 < bytes_.size() && bytes_[pos_ + 1] == '"') {
            field += '"';
            pos_ += 2;
            continue;
          }
          ++pos_;
          break;
        }
        if (is_line_break(c)) {
          const std::size_t from = pos_;
          end_line();
          field.append(bytes_.substr(from, pos_ - from));
        } else {
          field += c;
          ++pos_;
        }
      }
      if (pos_ < bytes_.size() && bytes_[pos_] != ',' && !is_line_break(bytes_[pos_]))
        fail_at(line_, pos_ - line_start_ + 1, "text after the closing quote of a field");
    } else {
      while (pos_ < bytes_.size() && bytes_[pos_] != ',' && !is_line_break(bytes_[pos_])) {
        if (bytes_[pos_] == '"')
          fail_at(line_, pos_ - line_start_ + 1, "a quote inside an unquoted field (quote the whole field and double the quote)");
        field += bytes_[pos_++];
      }
    }
    record.fields.push_back(std::move(field));
    record.columns.push_back(column);
    if (pos_ >= bytes_.size()) break;
    if (bytes_[pos_] == ',') {
      ++pos_;
      continue;
    }
    end_line();
    break;
  }
  return !any_quoted && record.fields.size() == 1 &&
         record.fields[0].find_first_not_of(" \t") == std::string::npos;
}

void CsvReader::fail(const CsvRecord& record, std::size_t field, const std::string& what) const {
  if (field < record.fields.size()) fail_at(record.line, record.columns[field], what);
  fail_at(record.line, 1, what);
}

void CsvReader::fail_at(std::size_t line, std::size_t column, const std::string& what) const {
  throw ParseError(name_ + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what);
}

std::vector<CsvRecord> parse_csv(std::string_view bytes, std::string_view name) {
  CsvReader reader(bytes, name);
  std::vector<CsvRecord> records;
  CsvRecord r;
  while (reader.next(r)) records.push_back(r);
  return records;
}

}  // namespace mnk::io
