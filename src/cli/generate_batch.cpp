// `manikin generate --batch PEOPLE.csv --out-dir DIR [--threads N] [--timing]`: one body per CSV row (in body_output.h's
// formats), on N threads (body_batch.h; default all cores).
// The CSV (RFC 4180, read by mnk_table_read): a header with a `gender` column and size item
// columns (ids with underscores or dashes), then one row per person; an empty cell leaves that
// item out, spaces around a cell are ignored. A bad row (no gender, a value in a column that is no
// size item, text in a number, a value the model refuses) is listed in DIR/summary.csv with its
// line and reason; every good row still gets its body, and the exit status is 1 if any row failed.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "body_batch.h"
#include "body_output.h"
#include "cli_common.h"
#include "generate_support.h"
#include "manikin/manikin.h"
#include "report_file.h"

namespace cli {

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "manikin: %s\n", message.c_str());
  return kFailure;
}

std::string trimmed(const char* cell) {
  const std::string s = cell ? cell : "";
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// A field of summary.csv, quoted (RFC 4180) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// What a header column holds.
struct Column {
  std::string id;      // size item id, "gender", or the header text of an unknown column
  bool known = false;  // gender or a size item of the model
};

// The request of data row `r` (table record r + 1), or the reason it cannot be made.
std::string row_request(const mnk_table* table, size_t record, const std::vector<Column>& header, int& gender,
                        std::vector<mnk_synth_item>& items) {
  const size_t n = mnk_table_field_count(table, record);
  auto where = [&](size_t c) {
    return "column " + std::to_string(mnk_table_column(table, record, c)) + " (" + header[c].id + ")";
  };
  if (n > header.size())
    return "has " + std::to_string(n) + " cells, the header " + std::to_string(header.size()) +
           " (a comma too many, or a value that needs quotes?)";
  if (n < header.size()) return "has " + std::to_string(n) + " cells, the header " + std::to_string(header.size());
  gender = -1;
  for (size_t c = 0; c < n; ++c) {
    const std::string cell = trimmed(mnk_table_field(table, record, c));
    if (header[c].id == "gender") {
      if (cell.empty()) return "no gender (" + where(c) + " is empty; female or male)";
      if ((gender = parse_gender(cell)) < 0) return where(c) + ": gender '" + cell + "' is not female or male";
    } else if (!cell.empty() && !header[c].known) {
      return where(c) + " holds '" + cell + "' but is no size item of the model ('manikin generate --list')";
    } else if (!cell.empty()) {
      double x = 0;
      if (!parse_double(cell, x)) return where(c) + ": '" + cell + "' is not a number";
      items.push_back({header[c].id.c_str(), x});
    }
  }
  return {};
}

}  // namespace

int generate_batch(mnk_model* model, const mnk_synth_request& base, const std::string& csv, const std::string& dir,
                   const std::string& ext, unsigned threads, bool timing, BodyWriter& writer) {
  if (!writer.prepare("." + ext)) return kFailure;
  mnk_table* raw = nullptr;
  if (mnk_table_read(&raw, csv.c_str()) != MNK_OK) return report_failure("cannot read the people file");
  const std::unique_ptr<mnk_table, void (*)(mnk_table*)> table(raw, mnk_table_free);
  if (mnk_table_record_count(raw) == 0) return fail(csv + " is empty: it needs a header with a 'gender' column");
  const std::vector<std::string> ids = size_items(model);
  std::vector<Column> header;
  bool has_gender = false;
  for (size_t c = 0; c < mnk_table_field_count(raw, 0); ++c) {
    Column col{dashes_to_underscores(trimmed(mnk_table_field(raw, 0, c)))};
    col.known = col.id == "gender" || std::find(ids.begin(), ids.end(), col.id) != ids.end();
    has_gender = has_gender || col.id == "gender";
    for (const Column& before : header)
      if (before.id == col.id) return fail(csv + ": column '" + col.id + "' appears twice in the header");
    if (!col.known)
      std::fprintf(stderr, "manikin: %s: column '%s' is no size item of the model; rows with a value there are refused\n",
                   csv.c_str(), col.id.c_str());
    header.push_back(col);
  }
  if (!has_gender) return fail(csv + ": the header has no 'gender' column");
  const size_t rows = mnk_table_record_count(raw) - 1;

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail("cannot make the folder " + dir + ": " + ec.message());
  // Summary columns: the achieved value of every measured size item (age is an input only).
  const std::vector<std::string> columns(ids.begin() + 1, ids.end());
  std::string summary = "row,line,gender,file";
  for (const auto& c : columns) summary += "," + c;
  summary += ",error\n";

  // Every row's request first, then the bodies of the good rows on `threads` threads (one
  // synthesizer each), then the summary in row order.
  std::vector<std::string> errors(rows), genders(rows), files(rows);
  std::vector<BodyJob> jobs;
  std::vector<std::size_t> job_row;
  for (std::size_t r = 0; r < rows; ++r) {
    int gender = -1;
    std::vector<mnk_synth_item> items;
    errors[r] = row_request(raw, r + 1, header, gender, items);
    if (gender >= 0) genders[r] = gender_string(gender);
    if (!errors[r].empty()) continue;
    files[r] = (std::filesystem::path(dir) / (std::to_string(r + 1) + "." + ext)).string();
    BodyJob job;
    job.gender = gender;
    for (const mnk_synth_item& item : items) job.ids.push_back(item.id), job.values.push_back(item.value);
    job.file = files[r];
    job.extrapolation = base.extrapolation;
    jobs.push_back(std::move(job));
    job_row.push_back(r);
  }
  std::vector<ThreadTiming> times;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<BodyOutcome> made = make_bodies(model, jobs, threads, false, "generate", writer, nullptr, nullptr,
                                                    &times, &base);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::vector<double>> achieved(rows, std::vector<double>(columns.size(), NAN));
  for (std::size_t j = 0; j < made.size(); ++j) {
    const std::size_t r = job_row[j];
    errors[r] = made[j].error;
    if (!made[j].error.empty()) continue;
    // make_bodies gives them by model item (`ids`' order); the columns are ids[1..] (no age).
    for (std::size_t c = 0; c < columns.size(); ++c) achieved[r][c] = made[j].achieved[c + 1];
  }
  std::size_t failed = 0;
  for (std::size_t r = 0; r < rows; ++r) {
    const std::string row = std::to_string(r + 1);
    const std::string line = std::to_string(mnk_table_line(raw, r + 1));
    summary += row + "," + line + "," + genders[r] + "," + (errors[r].empty() ? csv_field(files[r]) : "");
    for (double a : achieved[r]) {
      char buf[32] = "";
      if (!std::isnan(a)) std::snprintf(buf, sizeof buf, "%.2f", a);
      summary += std::string(",") + buf;
    }
    summary += "," + csv_field(errors[r]) + "\n";
    if (!errors[r].empty()) {
      ++failed;
      std::fprintf(stderr, "manikin: %s row %s (line %s): %s\n", csv.c_str(), row.c_str(), line.c_str(), errors[r].c_str());
    }
  }
  const std::string summary_path = (std::filesystem::path(dir) / "summary.csv").string();
  if (!write_report(summary_path, summary)) return kFailure;
  std::printf("%zu of %zu bodies written to %s in %.1f s (%.2f bodies/s); achieved values in %s\n", rows - failed, rows,
              dir.c_str(), seconds, static_cast<double>(jobs.size()) / seconds, summary_path.c_str());
  if (timing && !jobs.empty()) print_thread_timing(times, jobs.size());
  if (failed)
    std::printf("%zu row%s failed: see the error column of %s\n", failed, failed == 1 ? "" : "s", summary_path.c_str());
  return failed ? kFailure : kOk;
}

}  // namespace cli
