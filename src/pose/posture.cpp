#include "pose/posture.h"

#include "core/error.h"
#include "io/text_scan.h"

namespace mnk::pose {

std::string_view posture_table_text();  // posture_table.cpp (generated)

namespace {

bool ends_with(std::string_view s, std::string_view p) {
  return s.size() >= p.size() && s.substr(s.size() - p.size()) == p;
}

// "name.X..." -> the .L or .R spelling; names without ".X" are unchanged.
std::string side_name(std::string_view name, char side) {
  std::string s(name);
  const auto at = s.find(".X");
  if (at != std::string::npos) s[at + 1] = side;
  return s;
}

}  // namespace

std::vector<Posture> parse_postures(std::string_view text, std::string_view name) {
  std::vector<Posture> out;
  io::LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    std::string_view rest = line;
    const auto fail = [&](const std::string& what) {
      throw ParseError(std::string(name) + ":" + std::to_string(lines.line_number()) + ": " + what);
    };
    std::vector<std::string_view> f;
    for (auto t = io::next_token(rest); !t.empty(); t = io::next_token(rest)) f.push_back(t);
    if (f.empty() || f[0].front() == '#') continue;
    if (f[0] == "posture") {
      if (f.size() < 2 || f.size() > 3 || (f.size() == 3 && f[2] != "seat"))
        fail("expected 'posture NAME [seat]'");
      for (const auto& p : out)
        if (p.name == f[1]) fail("posture '" + std::string(f[1]) + "' is declared twice");
      out.push_back({std::string(f[1]), f.size() == 3, {}});
      continue;
    }
    if (out.empty() || out.back().name != f[0])
      fail("rule for '" + std::string(f[0]) + "' outside its posture's block (declare 'posture " + std::string(f[0]) +
           "' first)");
    if (f.size() < 3) fail("expected 'POSTURE BONE RULE ...'");
    PostureRule r;
    r.bone = std::string(f[1]);
    auto numbers = [&](std::size_t first, const char* what) {
      if (f.size() != first + 3) fail(std::string("expected ") + what);
      Eigen::Vector3d v;
      for (int k = 0; k < 3; ++k)
        if (!io::parse_double(f[first + k], v[k])) fail("'" + std::string(f[first + k]) + "' is not a number");
      return v;
    };
    if (f[2] == "aim") {
      if (f.size() < 4) fail("expected 'aim JOINT dx dy dz'");
      r.kind = RuleKind::Aim;
      r.joint = std::string(f[3]);
      r.value = numbers(4, "'aim JOINT dx dy dz'");
      if (!(r.value.norm() > 0)) fail("the aim direction is zero");
      r.value.normalize();
    } else if (f[2] == "keep") {
      if (f.size() != 3) fail("'keep' takes no arguments");
      r.kind = RuleKind::Keep;
    } else if (f[2] == "rotate") {
      r.kind = RuleKind::Rotate;
      r.value = numbers(3, "'rotate rx ry rz'");
    } else if (f[2] == "turn") {
      r.kind = RuleKind::Turn;
      if (f.size() != 7 || !io::parse_double(f[6], r.degrees)) fail("expected 'turn ax ay az degrees'");
      f.pop_back();
      r.value = numbers(3, "'turn ax ay az degrees'");
      if (!(r.value.norm() > 0)) fail("the turn axis is zero");
      r.value.normalize();
    } else {
      fail("unknown rule '" + std::string(f[2]) + "' (aim, keep, rotate, turn)");
    }
    if (ends_with(r.bone, ".X") || r.bone.find(".X") != std::string::npos) {
      PostureRule left = r, right = r;
      left.bone = side_name(r.bone, 'L');
      left.joint = side_name(r.joint, 'L');
      right.bone = side_name(r.bone, 'R');
      right.joint = side_name(r.joint, 'R');
      if (r.kind == RuleKind::Aim) right.value.x() = -right.value.x();
      if (r.kind == RuleKind::Rotate || r.kind == RuleKind::Turn) right.value.tail<2>() = -right.value.tail<2>();
      out.back().rules.push_back(std::move(left));
      out.back().rules.push_back(std::move(right));
    } else {
      out.back().rules.push_back(std::move(r));
    }
  }
  return out;
}

const std::vector<Posture>& builtin_postures() {
  static const std::vector<Posture> postures = parse_postures(posture_table_text(), "src/pose/postures.txt");
  return postures;
}

const Posture& find_posture(std::string_view name) {
  std::string known;
  for (const auto& p : builtin_postures()) {
    if (p.name == name) return p;
    known += (known.empty() ? "" : ", ") + p.name;
  }
  throw NotFoundError("no posture '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace mnk::pose
