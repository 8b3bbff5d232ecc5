#include "io/ply_format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/binary_io.h"
#include "io/mesh_builder.h"
#include "io/read_errors.h"
#include "io/text_scan.h"

namespace mnk::io {

namespace {

// ---- header ---------------------------------------------------------------------------------

enum class Scalar : uint8_t { I8, U8, I16, U16, I32, U32, F32, F64 };

struct ScalarInfo {
  const char* name;
  const char* alias;
  std::size_t size;
  bool integer;
  int64_t min, max;  // value range of the integer types
};

// Indexed by Scalar.
constexpr ScalarInfo kScalars[] = {
    {"char", "int8", 1, true, INT8_MIN, INT8_MAX},       {"uchar", "uint8", 1, true, 0, UINT8_MAX},
    {"short", "int16", 2, true, INT16_MIN, INT16_MAX},   {"ushort", "uint16", 2, true, 0, UINT16_MAX},
    {"int", "int32", 4, true, INT32_MIN, INT32_MAX},     {"uint", "uint32", 4, true, 0, UINT32_MAX},
    {"float", "float32", 4, false, 0, 0},                {"double", "float64", 8, false, 0, 0},
};

const ScalarInfo& info(Scalar t) { return kScalars[static_cast<int>(t)]; }

bool scalar_from_name(std::string_view s, Scalar& out) {
  for (int i = 0; i < 8; ++i)
    if (s == kScalars[i].name || s == kScalars[i].alias) {
      out = static_cast<Scalar>(i);
      return true;
    }
  return false;
}

struct Property {
  std::string name;
  bool is_list = false;
  Scalar count_type = Scalar::U8;  // lists only
  Scalar type = Scalar::F32;       // the value type, or the item type of a list
};

enum class Role { Other, Vertex, Face };

struct Element {
  std::string name;
  uint64_t count = 0;
  std::size_t line = 0;  // header line declaring it, for error messages
  std::vector<Property> properties;
  Role role = Role::Other;
  int xyz[3] = {-1, -1, -1};  // vertex: property index of x, y, z
  int indices = -1;           // face: property index of the corner list
};

enum class Layout { Ascii, BinaryLE, BinaryBE };

struct Header {
  Layout layout = Layout::Ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;  // first byte after end_header's line
  std::size_t body_line = 0;    // line number of that byte (ASCII bodies)
  uint64_t vertex_count = 0;
};

// Minimum bytes one item of `e` occupies: binary, the fixed sizes (a list at least its count);
// ASCII, one character and one separator per value.
uint64_t min_item_bytes(const Element& e, Layout layout) {
  uint64_t n = 0;
  for (const Property& p : e.properties)
    n += layout == Layout::Ascii ? 2 : info(p.is_list ? p.count_type : p.type).size;
  return n;
}

void assign_roles(Header& h, std::string_view name) {
  const Element *vertex = nullptr, *face = nullptr;
  for (Element& e : h.elements) {
    const auto at = [&](const std::string& what) { fail_at_line(name, e.line, what); };
    if (e.name == "vertex") {
      if (vertex) at("a second 'vertex' element");
      vertex = &e;
      e.role = Role::Vertex;
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const Property& p = e.properties[i];
        const int k = p.name == "x" ? 0 : p.name == "y" ? 1 : p.name == "z" ? 2 : -1;
        if (k < 0) continue;
        if (p.is_list) at("vertex property '" + p.name + "' is a list, not a number");
        if (e.xyz[k] >= 0) at("vertex property '" + p.name + "' is declared twice");
        e.xyz[k] = i;
      }
      for (int k = 0; k < 3; ++k)
        if (e.xyz[k] < 0) at(std::string("the vertex element has no '") + "xyz"[k] + "' property");
      if (e.count > kMaxMeshElements)
        at("the file announces " + std::to_string(e.count) +
           " vertices; manikin addresses vertices with int32 indices (at most 2147483647)");
      h.vertex_count = e.count;
    } else if (e.name == "face") {
      if (face) at("a second 'face' element");
      face = &e;
      e.role = Role::Face;
      for (int i = 0; i < static_cast<int>(e.properties.size()); ++i) {
        const Property& p = e.properties[i];
        if (p.name != "vertex_indices" && p.name != "vertex_index") continue;
        if (!p.is_list) at("face property '" + p.name + "' is not a list");
        if (!info(p.type).integer) at("face property '" + p.name + "' has non-integer indices");
        if (e.indices >= 0) at("the face element has two corner lists");
        e.indices = i;
      }
      if (e.indices < 0 && e.count > 0) at("the face element has no 'vertex_indices' list");
    }
  }
  if (!vertex) throw ParseError(std::string(name) + ": the PLY header declares no 'vertex' element");
}

Header parse_header(std::string_view bytes, std::string_view name) {
  Header h;
  LineReader lines(bytes);
  std::string_view line;
  auto trimmed = [](std::string_view s) {
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
  };
  if (!lines.next(line) || trimmed(line) != "ply")
    fail_at_line(name, 1, "not a PLY file: the first line is not 'ply'");
  bool have_format = false, ended = false;
  while (!ended && lines.next(line)) {
    const std::size_t ln = lines.line_number();
    const auto at = [&](const std::string& what) { fail_at_line(name, ln, what); };
    std::string_view rest = line;
    const std::string_view key = next_token(rest);
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "end_header") {
      ended = true;
    } else if (key == "format") {
      if (have_format) at("a second 'format' line");
      have_format = true;
      const std::string_view layout = next_token(rest), version = next_token(rest);
      if (layout == "ascii") h.layout = Layout::Ascii;
      else if (layout == "binary_little_endian") h.layout = Layout::BinaryLE;
      else if (layout == "binary_big_endian") h.layout = Layout::BinaryBE;
      else at("unknown PLY format '" + std::string(layout) + "'");
      if (version != "1.0") at("unsupported PLY version '" + std::string(version) + "' (only 1.0 exists)");
    } else if (key == "element") {
      Element e;
      e.name = std::string(next_token(rest));
      int64_t count = -1;
      const std::string_view c = next_token(rest);
      if (e.name.empty() || !parse_int64(c, count) || count < 0)
        at("expected 'element NAME COUNT' with a count >= 0");
      e.count = static_cast<uint64_t>(count);
      e.line = ln;
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) at("a property before any element");
      Property p;
      std::string_view t = next_token(rest);
      if (t == "list") {
        p.is_list = true;
        const std::string_view ct = next_token(rest);
        if (!scalar_from_name(ct, p.count_type) || !info(p.count_type).integer)
          at("list count type '" + std::string(ct) + "' is not an integer type");
        t = next_token(rest);
      }
      if (!scalar_from_name(t, p.type)) at("unknown property type '" + std::string(t) + "'");
      p.name = std::string(next_token(rest));
      if (p.name.empty()) at("property without a name");
      h.elements.back().properties.push_back(std::move(p));
    } else {
      at("unexpected header line starting with '" + std::string(key) + "'");
    }
    if (!ended && !next_token(rest).empty()) at("unexpected text at the end of the line");
  }
  if (!ended) fail_at_line(name, lines.line_number(), "the header has no 'end_header' line (truncated?)");
  if (!have_format) fail_at_line(name, 1, "the header has no 'format' line");
  h.body_offset = lines.offset();
  h.body_line = lines.line_number() + 1;

  // Refuse counts the remaining bytes cannot hold before anything is allocated for them.
  const uint64_t remaining = bytes.size() - h.body_offset;
  const uint64_t slack = h.layout == Layout::Ascii ? 1 : 0;  // the last value needs no separator
  uint64_t needed = 0;
  for (const Element& e : h.elements) {
    const uint64_t each = min_item_bytes(e, h.layout);
    needed = saturating_add(needed, min_bytes_for(e.count, each));
    if (needed > remaining + slack)
      fail_at_line(name, e.line, "the header announces " + std::to_string(e.count) + " '" + e.name +
                                     "' elements of at least " + std::to_string(each) + " bytes each, but only " +
                                     std::to_string(remaining) + " bytes follow the header");
  }
  assign_roles(h, name);
  return h;
}

// ---- body readers: the same element loop runs over ASCII tokens or binary values ------------

// Names the item being read, for error messages.
struct Item {
  const Element* element = nullptr;
  uint64_t index = 0;
  std::string describe() const {
    return element ? "'" + element->name + "' " + std::to_string(index) + " of " + std::to_string(element->count)
                   : std::string("the end");
  }
};

class AsciiBody {
 public:
  AsciiBody(std::string_view body, std::size_t first_line, std::string_view name)
      : tokens_(body, first_line), name_(name) {}
  Item item;

  [[noreturn]] void fail(const std::string& what) const { fail_at_line(name_, tokens_.line(), what); }

  int64_t read_int(Scalar t) {
    const std::string_view tok = token();
    int64_t v = 0;
    if (!parse_int64(tok, v) || v < info(t).min || v > info(t).max)
      fail("'" + std::string(tok) + "' is not a valid " + info(t).name + " in " + item.describe());
    return v;
  }
  double read_double(Scalar t) {
    const std::string_view tok = token();
    double v = 0;
    if (!parse_double(tok, v)) fail("'" + std::string(tok) + "' is not a number in " + item.describe());
    return v;
  }
  void skip(Scalar t, uint64_t n) {
    for (uint64_t i = 0; i < n; ++i) token();
  }
  // ASCII lists are bounded by the tokens actually present.
  void check_list(Scalar, uint64_t) {}
  bool at_end() { return tokens_.at_end(); }

 private:
  std::string_view token() {
    const std::string_view tok = tokens_.next();
    if (tok.empty()) fail("the file ends inside " + item.describe() + " (truncated?)");
    return tok;
  }
  TokenReader tokens_;
  std::string_view name_;
};

class BinaryBody {
 public:
  BinaryBody(std::string_view bytes, std::size_t start, bool big_endian, std::string_view name)
      : bytes_(bytes), pos_(start), big_(big_endian), name_(name) {}
  Item item;

  [[noreturn]] void fail(const std::string& what) const { fail_at_byte(name_, value_start_, what); }

  int64_t read_int(Scalar t) {
    const char* p = take(info(t).size);
    switch (t) {
      case Scalar::I8: return load_value<int8_t>(p, big_);
      case Scalar::U8: return load_value<uint8_t>(p, big_);
      case Scalar::I16: return load_value<int16_t>(p, big_);
      case Scalar::U16: return load_value<uint16_t>(p, big_);
      case Scalar::I32: return load_value<int32_t>(p, big_);
      case Scalar::U32: return load_value<uint32_t>(p, big_);
      default: fail("internal: read_int on a floating-point property");
    }
  }
  double read_double(Scalar t) {
    if (t == Scalar::F32) return load_value<float>(take(4), big_);
    if (t == Scalar::F64) return load_value<double>(take(8), big_);
    return static_cast<double>(read_int(t));
  }
  void skip(Scalar t, uint64_t n) {
    check_list(t, n);
    take(static_cast<std::size_t>(n * info(t).size));
  }
  // Fails unless n values of type t fit in the bytes left (before anything is sized for them).
  void check_list(Scalar t, uint64_t n) {
    if (n > (bytes_.size() - pos_) / info(t).size) {
      value_start_ = pos_;
      fail("a list of " + std::to_string(n) + " " + info(t).name + " values in " + item.describe() +
           " runs past the end of the file (" + std::to_string(bytes_.size() - pos_) + " bytes left)");
    }
  }
  // One line break ("\n" or "\r\n") after the last element is accepted: many writers end
  // the file with one. Anything more is refused, as it may be data the header miscounts.
  bool at_end() {
    value_start_ = pos_;
    const std::string_view rest = bytes_.substr(pos_);
    return rest.empty() || rest == "\n" || rest == "\r\n";
  }

 private:
  const char* take(std::size_t n) {
    value_start_ = pos_;
    if (n > bytes_.size() - pos_) fail("the file ends inside " + item.describe() + " (truncated?)");
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::string_view bytes_;
  std::size_t pos_;
  std::size_t value_start_ = 0;
  bool big_;
  std::string_view name_;
};

template <class Body>
void skip_property(Body& body, const Property& p) {
  if (!p.is_list) return body.skip(p.type, 1);
  const int64_t n = body.read_int(p.count_type);
  if (n < 0) body.fail("negative list length " + std::to_string(n) + " in " + body.item.describe());
  body.skip(p.type, static_cast<uint64_t>(n));
}

template <class Body>
void read_body(Body& body, const Header& h, MeshBuilder& mesh) {
  std::vector<int32_t> polygon;
  for (const Element& e : h.elements) {
    if (e.properties.empty()) continue;  // items without properties occupy no bytes
    body.item.element = &e;
    for (uint64_t i = 0; i < e.count; ++i) {
      body.item.index = i;
      double xyz[3] = {0, 0, 0};
      for (int pi = 0; pi < static_cast<int>(e.properties.size()); ++pi) {
        const Property& p = e.properties[pi];
        if (e.role == Role::Vertex && (pi == e.xyz[0] || pi == e.xyz[1] || pi == e.xyz[2])) {
          const int k = pi == e.xyz[0] ? 0 : pi == e.xyz[1] ? 1 : 2;
          xyz[k] = body.read_double(p.type);
          if (!std::isfinite(xyz[k])) body.fail("vertex " + std::to_string(i) + " has a non-finite coordinate");
        } else if (e.role == Role::Face && pi == e.indices) {
          const int64_t n = body.read_int(p.count_type);
          if (n < 3) body.fail("face " + std::to_string(i) + " has " + std::to_string(n) + " corners, needs at least 3");
          body.check_list(p.type, static_cast<uint64_t>(n));
          if (!mesh.triangles_fit(static_cast<std::size_t>(n - 2)))
            body.fail("more than 2147483647 triangles (the int32 index limit)");
          polygon.clear();
          for (int64_t k = 0; k < n; ++k) {
            const int64_t v = body.read_int(p.type);
            if (v < 0 || static_cast<uint64_t>(v) >= h.vertex_count)
              body.fail("face " + std::to_string(i) + " uses vertex index " + std::to_string(v) + ", outside [0, " +
                        std::to_string(h.vertex_count) + ")");
            polygon.push_back(static_cast<int32_t>(v));
          }
          mesh.add_polygon(polygon.data(), polygon.size());
        } else {
          skip_property(body, p);
        }
      }
      if (e.role == Role::Vertex) mesh.add_vertex(xyz[0], xyz[1], xyz[2]);
    }
  }
  body.item = Item{};
  if (!body.at_end()) body.fail("unexpected data after the last element the header announces");
}

}  // namespace

TriMesh parse_ply(std::string_view bytes, std::string_view name) {
  const Header h = parse_header(bytes, name);
  MeshBuilder mesh;
  // The header check bounds both counts by the file size.
  uint64_t faces = 0;
  for (const Element& e : h.elements)
    if (e.role == Role::Face) faces = e.count;
  mesh.reserve(static_cast<std::size_t>(h.vertex_count),
               static_cast<std::size_t>(std::min<uint64_t>(faces, kMaxMeshElements)));
  if (h.layout == Layout::Ascii) {
    AsciiBody body(bytes.substr(h.body_offset), h.body_line, name);
    read_body(body, h, mesh);
  } else {
    BinaryBody body(bytes, h.body_offset, h.layout == Layout::BinaryBE, name);
    read_body(body, h, mesh);
  }
  return mesh.build();
}

std::string format_ply(const TriMesh& mesh, Encoding encoding) {
  const char* layout = encoding == Encoding::Ascii      ? "ascii"
                       : encoding == Encoding::BinaryBE ? "binary_big_endian"
                                                        : "binary_little_endian";
  std::string out = std::string("ply\nformat ") + layout + " 1.0\ncomment written by manikin\n";
  out += "element vertex " + std::to_string(mesh.vertex_count()) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
  out += "element face " + std::to_string(mesh.face_count()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  if (encoding == Encoding::Ascii) {
    out.reserve(out.size() + mesh.vertex_count() * 64 + mesh.face_count() * 24);
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
      out += format_double(mesh.V(v, 0)) + ' ' + format_double(mesh.V(v, 1)) + ' ' + format_double(mesh.V(v, 2)) + '\n';
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      out += "3 " + std::to_string(mesh.F(f, 0)) + ' ' + std::to_string(mesh.F(f, 1)) + ' ' +
             std::to_string(mesh.F(f, 2)) + '\n';
    return out;
  }
  const bool big = encoding == Encoding::BinaryBE;
  out.reserve(out.size() + mesh.vertex_count() * 24 + mesh.face_count() * 13);
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k) append_value<double>(out, mesh.V(v, k), big);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    append_value<uint8_t>(out, 3, big);
    for (int k = 0; k < 3; ++k) append_value<int32_t>(out, mesh.F(f, k), big);
  }
  return out;
}

}  // namespace mnk::io
