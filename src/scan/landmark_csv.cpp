#include "scan/landmark_csv.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "io/csv_reader.h"
#include "io/text_scan.h"

namespace mnk::scan {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && io::is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && io::is_space(s.back())) s.remove_suffix(1);
  return s;
}

}  // namespace

std::vector<NamedPoint> parse_landmark_csv(std::string_view text, std::string_view name) {
  io::CsvReader reader(text, name, '#');
  io::CsvRecord r;
  std::vector<NamedPoint> out;
  std::set<std::string, std::less<>> seen;
  bool first = true;
  while (reader.next(r)) {
    const std::size_t nf = r.fields.size();
    if (nf > 4) reader.fail(r, 4, "more than 4 fields (expected name,x,y,z)");
    if (nf != 4) reader.fail(r, 0, std::to_string(nf) + " fields, expected name,x,y,z");
    std::string_view f[4];
    for (std::size_t k = 0; k < 4; ++k) f[k] = trim(r.fields[k]);
    const bool header = first && f[0] == "name" && f[1] == "x" && f[2] == "y" && f[3] == "z";
    first = false;
    if (header) continue;
    auto fail = [&](std::size_t field, const std::string& why) { reader.fail(r, field, why); };
    if (f[0].empty()) fail(0, "empty landmark name");
    if (f[0].size() > kMaxLandmarkName) fail(0, "landmark name longer than " + std::to_string(kMaxLandmarkName) + " bytes");
    for (const char ch : f[0])
      if (static_cast<unsigned char>(ch) < 0x21 || ch == 0x7f) fail(0, "landmark name has a control or space character");
    NamedPoint p;
    p.name = std::string(f[0]);
    for (std::size_t k = 0; k < 3; ++k) {
      double v = 0;
      if (!io::parse_double(f[k + 1], v) || !std::isfinite(v))
        fail(k + 1, "coordinate " + std::string("xyz").substr(k, 1) + " of '" + p.name + "' is not a finite number");
      p.position[static_cast<Eigen::Index>(k)] = v;
    }
    if (!seen.insert(p.name).second) fail(0, "landmark '" + p.name + "' appears twice");
    if (out.size() == kMaxLandmarkRows) fail(0, "more than " + std::to_string(kMaxLandmarkRows) + " landmarks");
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace mnk::scan
