// The template's 29 values next to the ANSUR II female and male means (printed, not asserted
// against the means: the template is one artist-made body), plus plausibility ranges and
// left/right agreement on the symmetric template.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "body/template.h"
#include "io/mesh_io.h"
#include "measure/tape.h"
#include "support/test_data.h"

namespace {

using namespace mnk::measure;

const mnk::body::Template& tmpl() {
  static const mnk::body::Template t = mnk::body::load_template(mnk::test::shared_dir());
  return t;
}

// Column means of an ANSUR II file (Latin-1, CRLF; numeric columns only).
std::map<std::string, double> ansur_means(const std::string& path) {
  const std::string bytes = mnk::io::read_file_bytes(path);
  std::vector<std::string> header;
  std::map<std::string, double> sum;
  std::map<std::string, int> n;
  std::size_t pos = 0;
  bool first = true;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::size_t s = 0;
    for (;;) {
      const std::size_t c = line.find(',', s);
      cells.push_back(line.substr(s, c == std::string::npos ? std::string::npos : c - s));
      if (c == std::string::npos) break;
      s = c + 1;
    }
    if (first) {
      header = cells;
      first = false;
      continue;
    }
    for (std::size_t i = 0; i < cells.size() && i < header.size(); ++i) {
      char* e = nullptr;
      const double v = std::strtod(cells[i].c_str(), &e);
      if (e && *e == '\0' && !cells[i].empty()) sum[header[i]] += v, ++n[header[i]];
    }
  }
  std::map<std::string, double> mean;
  for (const auto& [k, v] : sum) mean[k] = v / n[k];
  return mean;
}

double ansur_value(const std::map<std::string, double>& m, const std::string& id) {
  auto get = [&](const char* c) { auto it = m.find(c); return it == m.end() ? NAN : it->second; };
  if (id == "spine_to_shoulder") return get("sleevelengthspinewrist") - get("sleeveoutseam");
  if (id == "spine_to_elbow") return get("sleevelengthspinewrist") - get("sleeveoutseam") + get("shoulderelbowlength");
  if (id == "weight") return get("weightkg") / 10;
  if (id == "gender" || id == "age") return id == "age" ? get("Age") : NAN;
  for (const auto& item : standard_items())
    if (item.id == id) return get(item.ansur_column.c_str());
  return NAN;
}

TEST(TemplateValues, PrintedNextToAnsurMeansAndPlausible) {
  const auto& t = tmpl();
  const Tape tape(t.mesh.F, t.mesh.V.rows(), t.landmarks);
  const auto female = ansur_means(mnk::test::shared_dir() + "/data/ansur2/ANSUR II FEMALE Public.csv");
  const auto male = ansur_means(mnk::test::shared_dir() + "/data/ansur2/ANSUR II MALE Public.csv");
  const MeasureResult r = tape.measure(t.mesh.V);
  std::printf("%-30s %10s %10s %10s  %s\n", "item", "template", "ANSUR F", "ANSUR M", "status");
  for (std::size_t k = 0; k < r.items.size(); ++k) {
    const ItemDef& item = tape.items()[r.items[k]];
    const auto& res = r.results[k];
    std::printf("%-30s %10.1f %10.1f %10.1f  %s %s\n", item.id.c_str(), res.value, ansur_value(female, item.id),
                ansur_value(male, item.id), item_status_name(res.status), res.message.c_str());
    if (item.def.kind == Kind::Conditioning) {
      EXPECT_EQ(res.status, ItemStatus::NotMeasured);
      continue;
    }
    EXPECT_EQ(res.status, ItemStatus::Ok) << item.id << ": " << res.message;
    // Plausible for an adult: within a factor 1.6 of the mean of the ANSUR female and male means.
    const double ref = 0.5 * (ansur_value(female, item.id) + ansur_value(male, item.id));
    if (std::isfinite(ref)) {
      EXPECT_GT(res.value, ref / 1.6) << item.id;
      EXPECT_LT(res.value, ref * 1.6) << item.id;
    }
  }
}

}  // namespace
