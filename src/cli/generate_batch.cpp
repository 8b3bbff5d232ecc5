// `manikin generate --batch PEOPLE.csv --out-dir DIR`: one body per CSV row.
// The CSV is plain (no quoted fields): a header with a `gender` column and size item columns
// (ids with underscores or dashes), then one row per person; an empty cell leaves that item out.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.h"
#include "generate_support.h"
#include "manikin/manikin.h"

namespace cli {

namespace {

std::vector<std::string> split_csv_line(std::string line) {
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t"), e = cell.find_last_not_of(" \t");
    cells.push_back(b == std::string::npos ? std::string() : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "manikin: %s\n", message.c_str());
  return kFailure;
}

// One row's body: writes the mesh and returns "" or the reason it failed; fills `achieved`
// (per summary column, NaN when not measured).
std::string make_body(mnk_synth* synth, const mnk_synth_request& req, const std::string& file,
                      const std::vector<std::string>& columns, std::vector<double>& achieved) {
  mnk_body* body = nullptr;
  mnk_mesh* mesh = nullptr;
  std::string error;
  if (mnk_synth_generate(&body, synth, &req) != MNK_OK ||
      mnk_body_mesh(&mesh, body) != MNK_OK || mnk_mesh_write(mesh, file.c_str(), nullptr) != MNK_OK) {
    error = mnk_error_last()->message;
  } else {
    achieved.assign(columns.size(), NAN);
    for (size_t k = 0; k < mnk_body_item_count(body); ++k) {
      mnk_body_item_info info = MNK_BODY_ITEM_INFO_INIT;
      mnk_body_item(body, k, &info);
      const auto it = std::find(columns.begin(), columns.end(), info.id);
      if (it != columns.end()) achieved[static_cast<std::size_t>(it - columns.begin())] = info.achieved;
    }
  }
  mnk_mesh_free(mesh);
  mnk_body_free(body);
  return error;
}

}  // namespace

int generate_batch(mnk_model* model, const mnk_synth_request& base, const std::string& csv, const std::string& dir,
                   const std::string& ext) {
  std::ifstream in(csv);
  if (!in) return fail("cannot read " + csv);
  std::string line;
  if (!std::getline(in, line)) return fail(csv + " is empty: it needs a header with a 'gender' column");
  const std::vector<std::string> ids = size_items(model);
  std::vector<std::string> header = split_csv_line(line);
  int gender_column = -1;
  for (std::size_t c = 0; c < header.size(); ++c) {
    header[c] = dashes_to_underscores(header[c]);
    if (header[c] == "gender") {
      gender_column = static_cast<int>(c);
    } else if (std::find(ids.begin(), ids.end(), header[c]) == ids.end()) {
      return fail(csv + ": column '" + header[c] + "' is no size item of the model ('manikin generate --list')");
    }
  }
  if (gender_column < 0) return fail(csv + ": the header has no 'gender' column");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) rows.push_back(split_csv_line(line));

  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail("cannot make the folder " + dir + ": " + ec.message());
  // Summary columns: the achieved value of every measured size item (age is an input only).
  std::vector<std::string> columns(ids.begin() + 1, ids.end());
  std::string summary = "row,gender,file";
  for (const auto& c : columns) summary += "," + c;
  summary += ",error\n";

  mnk_synth* synth = nullptr;
  if (mnk_synth_new(&synth, model) != MNK_OK) return report_failure("cannot make a synthesizer");
  ProgressBar bar;
  bar.unit = "bodies";
  std::size_t failed = 0;
  draw_progress("generate", 0, rows.size(), &bar);  // the rate counts from here
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const std::vector<std::string>& cells = rows[r];
    const std::string row = std::to_string(r + 1);
    const std::string file = (std::filesystem::path(dir) / (row + "." + ext)).string();
    std::string error;
    int gender = -1;
    std::vector<std::string> names;
    std::vector<mnk_synth_item> items;
    if (cells.size() != header.size()) {
      error = "has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(header.size());
    } else if ((gender = parse_gender(cells[static_cast<std::size_t>(gender_column)])) < 0) {
      error = "gender '" + cells[static_cast<std::size_t>(gender_column)] + "' is not female or male";
    } else {
      for (std::size_t c = 0; c < header.size() && error.empty(); ++c) {
        if (static_cast<int>(c) == gender_column || cells[c].empty()) continue;
        double x = 0;
        if (!parse_double(cells[c], x)) error = header[c] + " '" + cells[c] + "' is not a number";
        names.push_back(header[c]);
        items.push_back({nullptr, x});
      }
    }
    std::vector<double> achieved(columns.size(), NAN);
    if (error.empty()) {
      for (std::size_t k = 0; k < items.size(); ++k) items[k].id = names[k].c_str();
      mnk_synth_request req = base;
      req.gender = gender;
      req.items = items.data();
      req.item_count = items.size();
      error = make_body(synth, req, file, columns, achieved);
    }
    summary += row + "," + (gender < 0 ? "" : gender_string(gender)) + "," + (error.empty() ? file : "");
    for (double a : achieved) {
      char buf[32] = "";
      if (!std::isnan(a)) std::snprintf(buf, sizeof buf, "%.2f", a);
      summary += std::string(",") + buf;
    }
    for (char& ch : error)
      if (ch == '"' || ch == '\n') ch = '\'';
    summary += error.empty() ? ",\n" : ",\"" + error + "\"\n";
    if (!error.empty()) {
      ++failed;
      end_progress(bar);
      std::fprintf(stderr, "manikin: %s row %s: %s\n", csv.c_str(), row.c_str(), error.c_str());
    }
    draw_progress("generate", r + 1, rows.size(), &bar);
  }
  end_progress(bar);
  mnk_synth_free(synth);
  const std::string summary_path = (std::filesystem::path(dir) / "summary.csv").string();
  std::ofstream(summary_path) << summary;
  std::printf("%zu of %zu bodies written to %s; achieved values in %s\n", rows.size() - failed, rows.size(),
              dir.c_str(), summary_path.c_str());
  return failed ? kFailure : kOk;
}

}  // namespace cli
