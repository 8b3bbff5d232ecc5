#include "scan/landmark_csv.h"

#include <cmath>
#include <set>

#include "core/error.h"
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
  io::LineReader lines(text);
  std::string_view line;
  std::vector<NamedPoint> out;
  std::set<std::string, std::less<>> seen;
  bool first = true;
  while (lines.next(line)) {
    auto fail = [&](const std::string& why) {
      throw ParseError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": " + why);
    };
    const std::string_view t = trim(line);
    if (t.empty() || t.front() == '#') continue;
    std::string_view f[4];
    std::string_view rest = t;
    int nf = 0;
    while (true) {
      const std::size_t c = rest.find(',');
      if (nf == 4) fail("more than 4 fields (expected name,x,y,z)");
      f[nf++] = trim(rest.substr(0, c));
      if (c == std::string_view::npos) break;
      rest.remove_prefix(c + 1);
    }
    if (nf != 4) fail(std::to_string(nf) + " fields, expected name,x,y,z");
    const bool header = first && f[0] == "name" && f[1] == "x" && f[2] == "y" && f[3] == "z";
    first = false;
    if (header) continue;
    if (f[0].empty()) fail("empty landmark name");
    if (f[0].size() > kMaxLandmarkName) fail("landmark name longer than " + std::to_string(kMaxLandmarkName) + " bytes");
    for (const char ch : f[0])
      if (static_cast<unsigned char>(ch) < 0x21 || ch == 0x7f) fail("landmark name has a control or space character");
    NamedPoint p;
    p.name = std::string(f[0]);
    for (int k = 0; k < 3; ++k) {
      double v = 0;
      if (!io::parse_double(f[k + 1], v) || !std::isfinite(v))
        fail("coordinate " + std::string("xyz").substr(static_cast<std::size_t>(k), 1) + " of '" + p.name +
             "' is not a finite number");
      p.position[k] = v;
    }
    if (!seen.insert(p.name).second) fail("landmark '" + p.name + "' appears twice");
    if (out.size() == kMaxLandmarkRows) fail("more than " + std::to_string(kMaxLandmarkRows) + " landmarks");
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace mnk::scan
