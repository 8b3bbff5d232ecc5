#include "io/ansur_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/error.h"
#include "io/csv_reader.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace mnk::io {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

int64_t to_id(const std::string& f, const CsvReader& reader, const CsvRecord& r, const char* what) {
  int64_t id = 0;
  if (!parse_int64(f, id) || id <= 0) reader.fail(r, 0, std::string(what) + " '" + f + "' is not a positive integer");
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
  CsvReader reader(bytes, name);
  CsvRecord header;
  if (!reader.next(header)) reader.fail_at(1, 1, "empty file, expected the ANSUR II header");
  const auto& h = header.fields;
  if (lower(h[0]) != "subjectid") reader.fail(header, 0, "first column is '" + h[0] + "', expected subjectid");
  auto find_col = [&](const char* col) {
    for (std::size_t k = 0; k < h.size(); ++k)
      if (lower(h[k]) == lower(col)) return k;
    reader.fail(header, h.size(), std::string("header has no column '") + col + "'");
  };
  const std::size_t gender_col = find_col("Gender");
  const std::size_t age_col = find_col("Age");
  const std::size_t race_col = find_col("DODRace");
  if (gender_col < 2) reader.fail(header, gender_col, "no measurement columns between the id and Gender");

  AnsurTable table;
  for (std::size_t k = 1; k < gender_col; ++k) table.columns.push_back(lower(h[k]));
  CsvRecord r;
  while (reader.next(r)) {
    const auto& f = r.fields;
    if (f.size() != h.size())
      reader.fail(r, std::min(f.size(), h.size()),
                  std::to_string(f.size()) + " fields, the header has " + std::to_string(h.size()));
    AnsurSubject s;
    s.id = to_id(f[0], reader, r, "subject id");
    for (std::size_t k = 1; k < gender_col; ++k) {
      double v = 0;
      if (!parse_double(f[k], v) || !std::isfinite(v) || v <= 0)
        reader.fail(r, k, "column " + table.columns[k - 1] + ": '" + f[k] + "' is not a positive number");
      s.values.push_back(v);
    }
    if (f[gender_col] == "Male") s.male = true;
    else if (f[gender_col] != "Female") reader.fail(r, gender_col, "Gender '" + f[gender_col] + "' is neither Male nor Female");
    if (!parse_double(f[age_col], s.age_years) || !(s.age_years > 0 && s.age_years < 150))
      reader.fail(r, age_col, "Age '" + f[age_col] + "' is not an age in years");
    int64_t race = 0;
    if (!parse_int64(f[race_col], race) || race < 1 || race > 9)
      reader.fail(r, race_col, "DODRace '" + f[race_col] + "' is not a code 1..9");
    s.dod_race = static_cast<int>(race);
    if (!table.by_id.emplace(s.id, table.subjects.size()).second)
      reader.fail(r, 0, "subject id " + std::to_string(s.id) + " appears twice");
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
  CsvReader reader(bytes, name);
  CsvRecord r;
  if (!reader.next(r) || r.fields.size() != 3 || lower(r.fields[0]) != "subjectid" || lower(r.fields[1]) != "gender" ||
      lower(r.fields[2]) != "split")
    reader.fail(r, 0, "expected the header 'subjectid,gender,split'");
  std::unordered_map<int64_t, Split> split;
  while (reader.next(r)) {
    const auto& f = r.fields;
    if (f.size() != 3) reader.fail(r, std::min<std::size_t>(f.size(), 3), std::to_string(f.size()) + " fields, expected 3");
    const int64_t id = to_id(f[0], reader, r, "subject id");
    Split s;
    if (f[2] == "train") s = Split::Train;
    else if (f[2] == "test") s = Split::Test;
    else reader.fail(r, 2, "split '" + f[2] + "' is neither train nor test");
    if (!split.emplace(id, s).second) reader.fail(r, 0, "subject id " + std::to_string(id) + " appears twice");
  }
  if (split.empty()) throw ParseError(std::string(name) + ": no subjects after the header");
  return split;
}

std::unordered_map<int64_t, Split> read_split(const std::string& path) {
  return parse_split_csv(read_file_bytes(path), path);
}

const char* split_name(Split s) { return s == Split::Train ? "train" : "test"; }

}  // namespace mnk::io
