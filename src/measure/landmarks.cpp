#include "measure/landmarks.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "io/text_scan.h"

namespace mnk::measure {

namespace {

void check(const Landmark& l) {
  if (l.id.empty()) throw InvalidInputError("a landmark has an empty id");
  if (l.weights.empty()) throw InvalidInputError("landmark " + l.id + " has no vertex weights");
  double sum = 0;
  for (const auto& [v, w] : l.weights) {
    if (v < 0 || !std::isfinite(w))
      throw InvalidInputError("landmark " + l.id + " has a negative vertex or non-finite weight");
    sum += w;
  }
  if (std::abs(sum - 1.0) > 1e-6)
    throw InvalidInputError("landmark " + l.id + ": weights sum to " + std::to_string(sum) + ", not 1");
}

}  // namespace

LandmarkSet::LandmarkSet(std::vector<Landmark> landmarks) {
  for (auto& l : landmarks) add(std::move(l));
}

void LandmarkSet::add(Landmark landmark) {
  check(landmark);
  if (find(landmark.id) >= 0) throw InvalidInputError("landmark " + landmark.id + " appears twice");
  landmarks_.push_back(std::move(landmark));
}

int LandmarkSet::find(std::string_view id) const {
  for (std::size_t i = 0; i < landmarks_.size(); ++i)
    if (landmarks_[i].id == id) return static_cast<int>(i);
  return -1;
}

int LandmarkSet::index(std::string_view id) const {
  const int i = find(id);
  if (i < 0) throw NotFoundError("no landmark named '" + std::string(id) + "'");
  return i;
}

Landmark surface_landmark(std::string id, const MatrixX3i& F, int32_t face, const Eigen::Vector3d& bary,
                          std::string rule) {
  if (face < 0 || face >= F.rows())
    throw InvalidInputError("landmark " + id + ": face " + std::to_string(face) + " is outside [0, " +
                            std::to_string(F.rows()) + ")");
  if (!bary.allFinite() || (bary.array() < -1e-9).any() || std::abs(bary.sum() - 1.0) > 1e-6)
    throw InvalidInputError("landmark " + id + ": barycentric coordinates must be >= 0 and sum to 1");
  Landmark l;
  l.id = std::move(id);
  l.face = face;
  l.bary = bary;
  for (int k = 0; k < 3; ++k)
    if (bary[k] != 0.0) l.weights.emplace_back(F(face, k), bary[k]);
  l.rule = std::move(rule);
  return l;
}

LandmarkSet parse_landmarks_csv(std::string_view text, const MatrixX3i& F, std::string_view name) {
  LandmarkSet set;
  io::LineReader lines(text);
  std::string_view line;
  bool header_seen = false;
  while (lines.next(line)) {
    if (line.empty() || line.front() == '#') continue;
    auto fail = [&](const std::string& what) {
      throw ParseError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    // Six fields; the last (rule) may itself contain commas.
    std::string_view field[6];
    std::string_view rest = line;
    for (int k = 0; k < 5; ++k) {
      const auto comma = rest.find(',');
      if (comma == std::string_view::npos) fail("expected 6 comma-separated fields");
      field[k] = rest.substr(0, comma);
      rest.remove_prefix(comma + 1);
    }
    field[5] = rest;
    if (!header_seen) {
      if (field[0] != "id" || field[1] != "face") fail("expected the header 'id,face,b0,b1,b2,rule'");
      header_seen = true;
      continue;
    }
    int64_t face = 0;
    Eigen::Vector3d b;
    if (!io::parse_int64(field[1], face)) fail("face '" + std::string(field[1]) + "' is not an integer");
    for (int k = 0; k < 3; ++k)
      if (!io::parse_double(field[2 + k], b[k])) fail("b" + std::to_string(k) + " is not a number");
    try {
      set.add(surface_landmark(std::string(field[0]), F, static_cast<int32_t>(face), b, std::string(field[5])));
    } catch (const InvalidInputError& e) {
      fail(e.what());
    }
  }
  if (!header_seen) throw ParseError(std::string(name) + ": no header line");
  return set;
}

std::string format_landmarks_csv(const LandmarkSet& set, std::string_view header_comment) {
  std::string out;
  io::LineReader lines(header_comment);
  std::string_view line;
  while (lines.next(line)) out += "# " + std::string(line) + "\n";
  out += "id,face,b0,b1,b2,rule\n";
  char buf[160];
  for (const auto& l : set.all()) {
    if (l.face < 0) continue;  // virtual points are not file data
    std::snprintf(buf, sizeof buf, "%s,%d,%.6f,%.6f,%.6f,", l.id.c_str(), l.face, l.bary[0], l.bary[1], l.bary[2]);
    out += buf + l.rule + "\n";
  }
  return out;
}

Eigen::Vector3d landmark_position(const Landmark& landmark, const MatrixX3d& V) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (const auto& [v, w] : landmark.weights) p += w * V.row(v).transpose();
  return p;
}

}  // namespace mnk::measure
