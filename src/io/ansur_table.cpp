#include "io/ansur_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace mnk::io {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// Splits a line (its CR already removed) at commas; quoted fields do not occur in ANSUR II.
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return out;
    start = comma + 1;
  }
}

std::string_view strip_cr(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

class Lines {
 public:
  Lines(std::string_view bytes, std::string_view name) : reader_(bytes), name_(name) {}
  // The next non-empty line, without its line end; false at the end.
  bool next(std::string_view& line) {
    while (reader_.next(line)) {
      line = strip_cr(line);
      if (!line.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw ParseError(std::string(name_) + ":" + std::to_string(reader_.line_number()) + ": " + what);
  }

 private:
  LineReader reader_;
  std::string_view name_;
};

int64_t to_id(std::string_view f, const Lines& lines, const char* what) {
  int64_t id = 0;
  if (!parse_int64(f, id) || id <= 0) lines.fail(std::string(what) + " '" + std::string(f) + "' is not a positive integer");
  return id;
}

}  // namespace

std::size_t AnsurTable::column(std::string_view name) const {
  const auto it = std::find(columns.begin(), columns.end(), lower(name));
  if (it == columns.end()) throw NotFoundError("ANSUR II has no measurement column '" + std::string(name) + "'");
  return static_cast<std::size_t>(it - columns.begin());
}

const AnsurSubject& AnsurTable::subject(int64_t id) const {
  const auto it = by_id.find(id);
  if (it == by_id.end()) throw NotFoundError("ANSUR II has no subject " + std::to_string(id));
  return subjects[it->second];
}

AnsurTable parse_ansur_csv(std::string_view bytes, std::string_view name) {
  Lines lines(bytes, name);
  std::string_view line;
  if (!lines.next(line)) lines.fail("empty file, expected the ANSUR II header");
  if (line.find('"') != std::string_view::npos) lines.fail("quoted fields are not supported");
  const auto header = fields(line);
  if (lower(header[0]) != "subjectid") lines.fail("first column is '" + std::string(header[0]) + "', expected subjectid");
  auto find_col = [&](const char* col) {
    for (std::size_t k = 0; k < header.size(); ++k)
      if (lower(header[k]) == lower(col)) return k;
    lines.fail(std::string("header has no column '") + col + "'");
  };
  const std::size_t gender_col = find_col("Gender");
  const std::size_t age_col = find_col("Age");
  const std::size_t race_col = find_col("DODRace");
  if (gender_col < 2) lines.fail("no measurement columns between the id and Gender");

  AnsurTable table;
  for (std::size_t k = 1; k < gender_col; ++k) table.columns.push_back(lower(header[k]));
  while (lines.next(line)) {
    const auto f = fields(line);
    if (f.size() != header.size())
      lines.fail(std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    AnsurSubject s;
    s.id = to_id(f[0], lines, "subject id");
    for (std::size_t k = 1; k < gender_col; ++k) {
      double v = 0;
      if (!parse_double(f[k], v) || !std::isfinite(v) || v <= 0)
        lines.fail("column " + table.columns[k - 1] + ": '" + std::string(f[k]) + "' is not a positive number");
      s.values.push_back(v);
    }
    if (f[gender_col] == "Male") s.male = true;
    else if (f[gender_col] != "Female") lines.fail("Gender '" + std::string(f[gender_col]) + "' is neither Male nor Female");
    if (!parse_double(f[age_col], s.age_years) || !(s.age_years > 0 && s.age_years < 150))
      lines.fail("Age '" + std::string(f[age_col]) + "' is not an age in years");
    int64_t race = 0;
    if (!parse_int64(f[race_col], race) || race < 1 || race > 9)
      lines.fail("DODRace '" + std::string(f[race_col]) + "' is not a code 1..9");
    s.dod_race = static_cast<int>(race);
    if (!table.by_id.emplace(s.id, table.subjects.size()).second)
      lines.fail("subject id " + std::to_string(s.id) + " appears twice");
    table.subjects.push_back(std::move(s));
  }
  if (table.subjects.empty()) throw ParseError(std::string(name) + ": no subject rows after the header");
  return table;
}

AnsurTable read_ansur(const std::string& ansur_dir) {
  const std::string male_path = ansur_dir + "/ANSUR II MALE Public.csv";
  const std::string female_path = ansur_dir + "/ANSUR II FEMALE Public.csv";
  AnsurTable table = parse_ansur_csv(read_file_bytes(male_path), male_path);
  AnsurTable female = parse_ansur_csv(read_file_bytes(female_path), female_path);
  if (female.columns != table.columns)
    throw ParseError(female_path + ": its measurement columns differ from " + male_path);
  for (auto& s : female.subjects) {
    if (!table.by_id.emplace(s.id, table.subjects.size()).second)
      throw ParseError(female_path + ": subject id " + std::to_string(s.id) + " is also in " + male_path);
    table.subjects.push_back(std::move(s));
  }
  return table;
}

std::unordered_map<int64_t, Split> parse_split_csv(std::string_view bytes, std::string_view name) {
  Lines lines(bytes, name);
  std::string_view line;
  if (!lines.next(line) || lower(line) != "subjectid,gender,split")
    lines.fail("expected the header 'subjectid,gender,split'");
  std::unordered_map<int64_t, Split> split;
  while (lines.next(line)) {
    const auto f = fields(line);
    if (f.size() != 3) lines.fail(std::to_string(f.size()) + " fields, expected 3");
    const int64_t id = to_id(f[0], lines, "subject id");
    Split s;
    if (f[2] == "train") s = Split::Train;
    else if (f[2] == "test") s = Split::Test;
    else lines.fail("split '" + std::string(f[2]) + "' is neither train nor test");
    if (!split.emplace(id, s).second) lines.fail("subject id " + std::to_string(id) + " appears twice");
  }
  if (split.empty()) throw ParseError(std::string(name) + ": no subjects after the header");
  return split;
}

std::unordered_map<int64_t, Split> read_split(const std::string& path) {
  return parse_split_csv(read_file_bytes(path), path);
}

const char* split_name(Split s) { return s == Split::Train ? "train" : "test"; }

}  // namespace mnk::io
