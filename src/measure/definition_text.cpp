#include "measure/definition_text.h"

#include <array>
#include <cmath>
#include <map>

#include "core/error.h"
#include "io/text_scan.h"

namespace mnk::measure {

namespace {

// One table per enum keeps the names of format and parse in one place.
template <class E>
using Names = std::vector<std::pair<E, const char*>>;

const Names<Kind>& kind_names() {
  static const Names<Kind> n = {{Kind::Conditioning, "conditioning"}, {Kind::Height, "height"},
                                {Kind::Distance, "distance"},         {Kind::Breadth, "breadth"},
                                {Kind::Girth, "girth"},               {Kind::SurfacePath, "surface_path"},
                                {Kind::Volume, "volume"},             {Kind::Weight, "weight"},
                                {Kind::Reach, "reach"},               {Kind::Chain, "chain"},
                                {Kind::SeatedHeight, "seated_height"}};
  return n;
}
const Names<Axis>& axis_names() {
  static const Names<Axis> n = {{Axis::X, "x"}, {Axis::Y, "y"}, {Axis::Z, "z"}};
  return n;
}
const Names<Projection>& projection_names() {
  static const Names<Projection> n = {
      {Projection::None, "none"}, {Projection::Horizontal, "horizontal"}, {Projection::Vertical, "vertical"}};
  return n;
}
const Names<PlaneKind>& plane_names() {
  static const Names<PlaneKind> n = {{PlaneKind::Horizontal, "horizontal"},
                                     {PlaneKind::ThroughPoints, "through_points"},
                                     {PlaneKind::ThroughTwoContainingAxis, "through_two_containing_axis"},
                                     {PlaneKind::NormalAlong, "normal_along"}};
  return n;
}
const Names<Search>& search_names() {
  static const Names<Search> n = {{Search::None, "none"}, {Search::Max, "max"}, {Search::Min, "min"},
                                   {Search::HighestSeparate, "highest_separate"}};
  return n;
}
const Names<IsoClass>& iso_names() {
  static const Names<IsoClass> n = {
      {IsoClass::None, "none"},           {IsoClass::Height, "height"}, {IsoClass::SmallGirth, "small_girth"},
      {IsoClass::Breadth, "breadth"},     {IsoClass::SegmentLength, "segment_length"},
      {IsoClass::Depth, "depth"},         {IsoClass::LargeGirth, "large_girth"},
      {IsoClass::Foot, "foot"},           {IsoClass::Head, "head"}, {IsoClass::Hand, "hand"}};
  return n;
}

template <class E>
const char* name_of(const Names<E>& names, E e) {
  for (const auto& [v, s] : names)
    if (v == e) return s;
  throw InternalError("enum value without a text name");
}

[[noreturn]] void fail(std::string_view file, std::size_t line, const std::string& what) {
  throw ParseError(std::string(file) + ":" + std::to_string(line) + ": " + what);
}

template <class E>
E value_of(const Names<E>& names, std::string_view s, std::string_view file, std::size_t line) {
  for (const auto& [v, n] : names)
    if (s == n) return v;
  fail(file, line, "unknown value '" + std::string(s) + "'");
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i)
    if (i == s.size() || s[i] == sep) {
      out.push_back(s.substr(start, i - start));
      start = i + 1;
    }
  return out;
}

std::string point_text(const PointRef& p) {
  std::string s;
  for (std::size_t i = 0; i < p.landmarks.size(); ++i) s += (i ? "+" : "") + p.landmarks[i];
  return s;
}
PointRef parse_point(std::string_view s, std::string_view file, std::size_t line) {
  PointRef p;
  for (auto part : split(s, '+')) {
    if (part.empty()) fail(file, line, "empty landmark id in point '" + std::string(s) + "'");
    p.landmarks.emplace_back(part);
  }
  return p;
}

std::string bound_text(const Bound& b) {
  return b.point.landmarks.empty() ? "-" : point_text(b.point) + "@" + io::format_double(b.offset);
}
Bound parse_bound(std::string_view s, std::string_view file, std::size_t line) {
  Bound b;
  if (s == "-") return b;
  const auto at = s.find('@');
  if (at == std::string_view::npos) fail(file, line, "bound '" + std::string(s) + "' lacks '@offset'");
  b.point = parse_point(s.substr(0, at), file, line);
  if (!io::parse_double(s.substr(at + 1), b.offset) || !std::isfinite(b.offset))
    fail(file, line, "bad offset in bound '" + std::string(s) + "'");
  return b;
}

std::string region_text(const Region& r) {
  std::string out;
  for (int a = 0; a < 3; ++a) out += bound_text(r.lo[a]) + " ";
  for (int a = 0; a < 3; ++a) out += bound_text(r.hi[a]) + (a < 2 ? " " : "");
  return out;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  for (auto t = io::next_token(s); !t.empty(); t = io::next_token(s)) out.push_back(t);
  return out;
}

double parse_number(std::string_view s, std::string_view file, std::size_t line) {
  double v = 0;
  if (!io::parse_double(s, v) || !std::isfinite(v)) fail(file, line, "'" + std::string(s) + "' is not a number");
  return v;
}

Region parse_region(std::string_view value, std::string_view file, std::size_t line) {
  const auto w = words(value);
  if (w.size() != 6) fail(file, line, "a region needs 6 bounds");
  Region r;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = parse_bound(w[a], file, line);
    r.hi[a] = parse_bound(w[3 + a], file, line);
  }
  return r;
}

}  // namespace

std::string format_items(const std::vector<ItemDef>& items) {
  std::string out;
  for (const ItemDef& it : items) {
    const Definition& d = it.def;
    out += "[" + it.id + "]\n";
    out += "name=" + it.name + "\nunit=" + it.unit + "\nansur_column=" + it.ansur_column + "\n";
    out += std::string("iso_class=") + name_of(iso_names(), it.iso_class) + "\nhow=" + it.how + "\n";
    out += std::string("kind=") + name_of(kind_names(), d.kind) + "\npoints=";
    for (std::size_t i = 0; i < d.points.size(); ++i) out += (i ? " " : "") + point_text(d.points[i]);
    out += std::string("\nprojection=") + name_of(projection_names(), d.projection);
    out += std::string("\naxis=") + name_of(axis_names(), d.axis) + "\nregion=" + region_text(d.region);
    out += std::string("\nplane=") + name_of(plane_names(), d.plane);
    out += "\nplane_offset=" + io::format_double(d.plane_offset);
    out += std::string("\nsearch=") + name_of(search_names(), d.search);
    out += "\nrange=" + bound_text(d.range_lo) + " " + bound_text(d.range_hi);
    out += std::string("\nclosed=") + (d.closed ? "1" : "0");
    out += "\nloop_region=" + region_text(d.loop_region);
    out += "\nexcluded_segments=";
    for (std::size_t i = 0; i < d.excluded_segments.size(); ++i)
      out += (i ? " " : "") + point_text(d.excluded_segments[i].first) + ">" + point_text(d.excluded_segments[i].second);
    out += "\nclip_side=" + std::to_string(d.clip_side) + "\n";
    // Keys added with the protocol table: written only when not at their default, so the
    // text of an item without them (every item of a model file written before) is unchanged.
    if (!d.segments.empty()) {
      out += "segments=";
      for (std::size_t i = 0; i < d.segments.size(); ++i) {
        const Segment& sg = d.segments[i];
        out += std::string(i ? " " : "") + (sg.sign > 0 ? "+" : "-") + point_text(sg.a) + ">" + point_text(sg.b);
        if (sg.axis >= 0) out += std::string(":") + "xyz"[sg.axis];
      }
      out += "\n";
    }
    if (d.hull_all) out += "hull_all=1\n";
    if (!d.parts.empty()) {
      out += "parts=";
      for (std::size_t i = 0; i < d.parts.size(); ++i) out += (i ? " " : "") + d.parts[i];
      out += "\n";
    }
    if (d.extent_side != 0) out += "extent_side=" + std::to_string(d.extent_side) + "\n";
    if (d.extreme != 0) out += "extreme=" + std::to_string(d.extreme) + "\n";
    if (d.from_seat) out += "from_seat=1\n";
    if (!it.posture.empty()) out += "posture=" + it.posture + "\n";
    if (!it.instrument.empty()) out += "instrument=" + it.instrument + "\n";
    if (!it.aliases.empty()) {
      out += "aliases=";
      for (std::size_t i = 0; i < it.aliases.size(); ++i) out += (i ? " " : "") + it.aliases[i];
      out += "\n";
    }
    if (it.ansur_scale != 1.0) out += "ansur_scale=" + io::format_double(it.ansur_scale) + "\n";
    if (!it.grade.empty()) out += "grade=" + it.grade + "\n";
  }
  return out;
}

std::vector<ItemDef> parse_items(std::string_view text, std::string_view name) {
  std::vector<ItemDef> items;
  io::LineReader lines(text);
  std::string_view line;
  std::map<std::string, int> seen;
  while (lines.next(line)) {
    const std::size_t ln = lines.line_number();
    if (line.empty()) continue;
    if (line.front() == '[') {
      if (line.back() != ']' || line.size() < 3) fail(name, ln, "bad item header");
      items.emplace_back();
      items.back().id = std::string(line.substr(1, line.size() - 2));
      if (seen[items.back().id]++) fail(name, ln, "item '" + items.back().id + "' appears twice");
      continue;
    }
    if (items.empty()) fail(name, ln, "a field before the first [item]");
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) fail(name, ln, "expected key=value");
    const std::string_view key = line.substr(0, eq), value = line.substr(eq + 1);
    ItemDef& it = items.back();
    Definition& d = it.def;
    if (key == "name") it.name = value;
    else if (key == "unit") it.unit = value;
    else if (key == "ansur_column") it.ansur_column = value;
    else if (key == "how") it.how = value;
    else if (key == "iso_class") it.iso_class = value_of(iso_names(), value, name, ln);
    else if (key == "kind") d.kind = value_of(kind_names(), value, name, ln);
    else if (key == "points") {
      d.points.clear();
      for (auto w : words(value)) d.points.push_back(parse_point(w, name, ln));
    } else if (key == "projection") d.projection = value_of(projection_names(), value, name, ln);
    else if (key == "axis") d.axis = value_of(axis_names(), value, name, ln);
    else if (key == "region") d.region = parse_region(value, name, ln);
    else if (key == "loop_region") d.loop_region = parse_region(value, name, ln);
    else if (key == "excluded_segments") {
      d.excluded_segments.clear();
      for (auto w : words(value)) {
        const auto gt = w.find('>');
        if (gt == std::string_view::npos) fail(name, ln, "an excluded segment is point>point, not '" + std::string(w) + "'");
        d.excluded_segments.emplace_back(parse_point(w.substr(0, gt), name, ln), parse_point(w.substr(gt + 1), name, ln));
      }
    } else if (key == "clip_side") {
      if (value != "-1" && value != "0" && value != "1") fail(name, ln, "clip_side must be -1, 0 or 1");
      d.clip_side = value == "1" ? 1 : value == "-1" ? -1 : 0;
    } else if (key == "segments") {
      d.segments.clear();
      for (auto w : words(value)) {
        Segment sg;
        if (w.size() < 4 || (w[0] != '+' && w[0] != '-'))
          fail(name, ln, "a segment is +a>b or -a>b (optionally :x, :y or :z), not '" + std::string(w) + "'");
        sg.sign = w[0] == '+' ? 1 : -1;
        w.remove_prefix(1);
        const auto colon = w.find(':');
        if (colon != std::string_view::npos) {
          const std::string_view ax = w.substr(colon + 1);
          if (ax != "x" && ax != "y" && ax != "z") fail(name, ln, "a segment axis is x, y or z");
          sg.axis = ax[0] - 'x';
          w = w.substr(0, colon);
        }
        const auto gt = w.find('>');
        if (gt == std::string_view::npos) fail(name, ln, "a segment is +a>b or -a>b, not '" + std::string(w) + "'");
        sg.a = parse_point(w.substr(0, gt), name, ln);
        sg.b = parse_point(w.substr(gt + 1), name, ln);
        d.segments.push_back(std::move(sg));
      }
    } else if (key == "hull_all") {
      if (value != "0" && value != "1") fail(name, ln, "hull_all must be 0 or 1");
      d.hull_all = value == "1";
    } else if (key == "extent_side") {
      if (value != "-1" && value != "0" && value != "1") fail(name, ln, "extent_side must be -1, 0 or 1");
      d.extent_side = value == "1" ? 1 : value == "-1" ? -1 : 0;
    } else if (key == "extreme") {
      if (value != "-1" && value != "0" && value != "1") fail(name, ln, "extreme must be -1, 0 or 1");
      d.extreme = value == "1" ? 1 : value == "-1" ? -1 : 0;
    } else if (key == "from_seat") {
      if (value != "0" && value != "1") fail(name, ln, "from_seat must be 0 or 1");
      d.from_seat = value == "1";
    } else if (key == "parts") {
      d.parts.clear();
      for (auto w : words(value)) d.parts.emplace_back(w);
    } else if (key == "posture") it.posture = value;
    else if (key == "instrument") it.instrument = value;
    else if (key == "grade") it.grade = value;
    else if (key == "aliases") {
      it.aliases.clear();
      for (auto w : words(value)) it.aliases.emplace_back(w);
    } else if (key == "ansur_scale") {
      it.ansur_scale = parse_number(value, name, ln);
      if (!(it.ansur_scale > 0)) fail(name, ln, "ansur_scale must be > 0");
    } else if (key == "plane") d.plane = value_of(plane_names(), value, name, ln);
    else if (key == "plane_offset") d.plane_offset = parse_number(value, name, ln);
    else if (key == "search") d.search = value_of(search_names(), value, name, ln);
    else if (key == "range") {
      const auto w = words(value);
      if (w.size() != 2) fail(name, ln, "a range needs 2 bounds");
      d.range_lo = parse_bound(w[0], name, ln);
      d.range_hi = parse_bound(w[1], name, ln);
    } else if (key == "closed") {
      if (value != "0" && value != "1") fail(name, ln, "closed must be 0 or 1");
      d.closed = value == "1";
    } else {
      fail(name, ln, "unknown key '" + std::string(key) + "'");
    }
  }
  if (items.empty()) throw ParseError(std::string(name) + ": no items");
  return items;
}

std::string format_landmark_set(const LandmarkSet& set) {
  std::string out;
  for (const Landmark& l : set.all()) {
    out += l.id + "|" + std::to_string(l.face) + "|";
    if (l.face >= 0)
      out += io::format_double(l.bary[0]) + " " + io::format_double(l.bary[1]) + " " + io::format_double(l.bary[2]);
    out += "|";
    for (std::size_t i = 0; i < l.weights.size(); ++i)
      out += (i ? " " : "") + std::to_string(l.weights[i].first) + ":" + io::format_double(l.weights[i].second);
    out += "|" + l.rule + "\n";
  }
  return out;
}

LandmarkSet parse_landmark_set(std::string_view text, std::string_view name) {
  std::vector<Landmark> list;
  io::LineReader lines(text);
  std::string_view line;
  while (lines.next(line)) {
    const std::size_t ln = lines.line_number();
    if (line.empty()) continue;
    const auto f = split(line, '|');
    if (f.size() < 5) fail(name, ln, "expected id|face|bary|weights|rule");
    Landmark l;
    l.id = std::string(f[0]);
    int64_t face = 0;
    if (!io::parse_int64(f[1], face) || face < -1 || face > INT32_MAX) fail(name, ln, "bad face index");
    l.face = static_cast<int32_t>(face);
    const auto b = words(f[2]);
    if (l.face >= 0) {
      if (b.size() != 3) fail(name, ln, "a surface landmark needs 3 barycentric coordinates");
      for (int k = 0; k < 3; ++k) l.bary[k] = parse_number(b[k], name, ln);
    } else if (!b.empty()) {
      fail(name, ln, "a virtual landmark has no barycentric coordinates");
    }
    for (auto w : words(f[3])) {
      const auto colon = w.find(':');
      int64_t v = 0;
      if (colon == std::string_view::npos || !io::parse_int64(w.substr(0, colon), v) || v < 0 || v > INT32_MAX)
        fail(name, ln, "bad weight '" + std::string(w) + "'");
      l.weights.emplace_back(static_cast<int32_t>(v), parse_number(w.substr(colon + 1), name, ln));
    }
    // The rule is free text and may itself contain '|'.
    std::string rule(f[4]);
    for (std::size_t k = 5; k < f.size(); ++k) rule += "|" + std::string(f[k]);
    l.rule = std::move(rule);
    list.push_back(std::move(l));
  }
  try {
    return LandmarkSet(std::move(list));
  } catch (const InvalidInputError& e) {
    throw ParseError(std::string(name) + ": " + e.what());
  }
}

}  // namespace mnk::measure
