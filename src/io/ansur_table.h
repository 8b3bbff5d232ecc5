// ANSUR II public working database (2012 US Army survey, ../shared/data/ansur2): the two CSV
// files (Latin-1, CRLF, comma-separated; read by io/csv_reader.h, RFC 4180) and split.csv. Quirks handled here: the
// female file names its id column "SubjectId", the male file "subjectid"; weightkg is kg x 10.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace mnk::io {

enum class Split { Train = 0, Test = 1 };

struct AnsurSubject {
  int64_t id = 0;
  bool male = false;
  double age_years = 0;
  int dod_race = 0;            // DODRace: 1 White, 2 Black, 3 Hispanic, 4 Asian, 5, 6, 8 other
  std::vector<double> values;  // the measurement columns, in the file's units (mm, weightkg kg x 10)
};

struct AnsurTable {
  std::vector<std::string> columns;  // measurement column names, lower case, in file order
  std::vector<AnsurSubject> subjects;

  // Index of a measurement column in `values`; NotFoundError when absent.
  std::size_t column(std::string_view name) const;
  double value(const AnsurSubject& s, std::string_view column_name) const {
    return s.values[column(column_name)];
  }
  // The subject with this id; NotFoundError when absent.
  const AnsurSubject& subject(int64_t id) const;

  std::unordered_map<int64_t, std::size_t> by_id;  // subject id -> index in subjects
};

// Parses one ANSUR II CSV. The measurement columns are those between the id column and
// "Gender"; each row must have as many fields as the header, a positive integer id, numeric
// measurements > 0, Gender "Male"/"Female", a numeric Age and DODRace. ParseError names the
// file, the line and the character column of the field ("file:12:31: column stature: ...") otherwise; a repeated id is a ParseError too.
AnsurTable parse_ansur_csv(std::string_view bytes, std::string_view name);

// Reads "ANSUR II MALE Public.csv" and "ANSUR II FEMALE Public.csv" from `ansur_dir` into one
// table (males first). The two files must have the same measurement columns.
AnsurTable read_ansur(const std::string& ansur_dir);

// split.csv: header "subjectid,gender,split", then one line per subject with split "train"
// or "test". ParseError on anything else or a repeated id.
std::unordered_map<int64_t, Split> parse_split_csv(std::string_view bytes, std::string_view name);
std::unordered_map<int64_t, Split> read_split(const std::string& path);

const char* split_name(Split s);

}  // namespace mnk::io
