#include "io/stl_format.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "io/binary_io.h"
#include "io/mesh_builder.h"
#include "io/read_errors.h"
#include "io/text_scan.h"

namespace mnk::io {

namespace {

constexpr std::size_t kHeaderBytes = 80;
constexpr std::size_t kPreambleBytes = 84;  // header + uint32 triangle count
constexpr std::size_t kTriangleBytes = 50;  // normal, 3 corners (12 float32) + uint16 attribute

using Position = std::array<double, 3>;

struct PositionHash {
  std::size_t operator()(const Position& p) const noexcept {
    // splitmix64's finalizer over the three bit patterns: std::hash of an integer is the
    // identity, which lets regular coordinates pile up in few buckets.
    uint64_t h = 0;
    for (double c : p) {
      uint64_t z;
      std::memcpy(&z, &c, sizeof z);
      z += h + 0x9e3779b97f4a7c15ull;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      h = z ^ (z >> 31);
    }
    return static_cast<std::size_t>(h);
  }
};

// Welds corners at equal positions into vertices numbered in order of first appearance.
class Welder {
 public:
  explicit Welder(std::size_t expected_corners) { index_.reserve(expected_corners); }
  // Returns the vertex index of a corner; -1 when a new vertex would exceed the int32 range.
  int32_t vertex(double x, double y, double z) {
    // Adding 0.0 turns -0.0 into +0.0, so that the two weld (they are the same position).
    const Position key{x + 0.0, y + 0.0, z + 0.0};
    const auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    if (!mesh.vertices_fit()) return -1;
    const int32_t v = mesh.add_vertex(x, y, z);  // the first appearance's values
    index_.emplace(key, v);
    return v;
  }
  MeshBuilder mesh;

 private:
  std::unordered_map<Position, int32_t, PositionHash> index_;
};

bool has_binary_size(std::string_view bytes) {
  if (bytes.size() < kPreambleBytes) return false;
  const uint64_t n = load_value<uint32_t>(bytes.data() + kHeaderBytes, false);
  return bytes.size() == kPreambleBytes + n * kTriangleBytes;
}


TriMesh parse_binary(std::string_view bytes, std::string_view name) {
  if (bytes.size() < kPreambleBytes)
    fail_at_byte(name, bytes.size(), "the file ends inside the 84-byte binary STL header (" +
                                         std::to_string(bytes.size()) + " bytes; truncated?)");
  const uint64_t n = load_value<uint32_t>(bytes.data() + kHeaderBytes, false);
  const uint64_t expected = kPreambleBytes + n * kTriangleBytes;
  if (bytes.size() != expected)
    fail_at_byte(name, kHeaderBytes,
                 "the header announces " + std::to_string(n) + " triangles, which take " + std::to_string(expected) +
                     " bytes, but the file has " + std::to_string(bytes.size()) +
                     (bytes.size() < expected ? " (truncated?)" : " (wrong count or trailing data)"));
  if (n > kMaxMeshElements)
    fail_at_byte(name, kHeaderBytes, "the file holds " + std::to_string(n) +
                                         " triangles; manikin addresses them with int32 (at most 2147483647)");
  // n is bounded by the file size checked above.
  Welder weld(static_cast<std::size_t>(n) * 3);
  weld.mesh.reserve(static_cast<std::size_t>(n), static_cast<std::size_t>(n));
  for (uint64_t t = 0; t < n; ++t) {
    const std::size_t base = kPreambleBytes + static_cast<std::size_t>(t) * kTriangleBytes;
    int32_t corner[3];
    for (int k = 0; k < 3; ++k) {
      const std::size_t at = base + 12 + 12 * static_cast<std::size_t>(k);  // after the normal
      double c[3];
      for (int j = 0; j < 3; ++j) {
        c[j] = load_value<float>(bytes.data() + at + 4 * j, false);
        if (!std::isfinite(c[j]))
          fail_at_byte(name, at + 4 * j, "triangle " + std::to_string(t) + " has a non-finite coordinate");
      }
      corner[k] = weld.vertex(c[0], c[1], c[2]);
      if (corner[k] < 0) fail_at_byte(name, at, "more than 2147483647 distinct vertices (the int32 index limit)");
    }
    weld.mesh.add_triangle(corner[0], corner[1], corner[2]);
  }
  return weld.mesh.build();
}

bool keyword_is(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(token[i])) != keyword[i]) return false;
  return true;
}

bool starts_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (is_space(bytes[i]) || bytes[i] == '\n')) ++i;
  return keyword_is(bytes.substr(i, 5), "solid");
}

TriMesh parse_ascii(std::string_view bytes, std::string_view name, ReadWarnings* warnings) {
  TokenReader tokens(bytes);
  Welder weld(0);
  std::size_t facets = 0;
  const auto fail = [&](const std::string& what) { fail_at_line(name, tokens.line(), what); };
  const auto expect = [&](std::string_view keyword, const char* context) {
    const std::string_view t = tokens.next();
    if (t.empty()) fail(std::string("the file ends ") + context + " (truncated?)");
    if (!keyword_is(t, keyword)) fail("expected '" + std::string(keyword) + "' " + context + ", found '" + std::string(t) + "'");
  };
  const auto number = [&](const char* what) {
    const std::string_view t = tokens.next();
    double v = 0;
    if (t.empty()) fail(std::string("the file ends inside ") + what + " (truncated?)");
    if (!parse_double(t, v)) fail("'" + std::string(t) + "' is not a number in " + what);
    return v;
  };
  bool any_solid = false;
  while (!tokens.at_end()) {
    expect("solid", any_solid ? "after 'endsolid'" : "at the start of an ASCII STL file");
    any_solid = true;
    tokens.skip_line();  // the solid's name
    const std::size_t facets_before = facets;
    for (;;) {
      const std::string_view t = tokens.next();
      if (t.empty()) {
        // The last facet is whole but 'endsolid' is missing: several writers omit it, and the
        // facets read are complete, so the mesh is kept with a warning.
        if (facets == facets_before) fail("the file ends inside a solid: 'endsolid' is missing (truncated?)");
        if (warnings)
          warnings->push_back(std::string(name) + ":" + std::to_string(tokens.line()) +
                           ": the file ends after a complete facet without 'endsolid' (accepted; truncated?)");
        break;
      }
      if (keyword_is(t, "endsolid")) {
        tokens.skip_line();
        break;
      }
      if (!keyword_is(t, "facet")) fail("expected 'facet' or 'endsolid', found '" + std::string(t) + "'");
      expect("normal", "after 'facet'");
      for (int k = 0; k < 3; ++k) number("a facet normal");  // recomputed from the corners when needed
      expect("outer", "inside a facet");
      expect("loop", "after 'outer'");
      int32_t corner[3];
      for (int k = 0; k < 3; ++k) {
        expect("vertex", "inside a facet loop (a facet has exactly 3 vertices)");
        double c[3];
        for (double& x : c) {
          x = number("a facet vertex");
          if (!std::isfinite(x)) fail("facet " + std::to_string(facets) + " has a non-finite coordinate");
        }
        corner[k] = weld.vertex(c[0], c[1], c[2]);
        if (corner[k] < 0) fail("more than 2147483647 distinct vertices (the int32 index limit)");
      }
      expect("endloop", "after the third vertex of a facet");
      expect("endfacet", "after 'endloop'");
      if (!weld.mesh.triangles_fit()) fail("more than 2147483647 triangles (the int32 index limit)");
      weld.mesh.add_triangle(corner[0], corner[1], corner[2]);
      ++facets;
    }
  }
  if (!any_solid) fail_at_line(name, 1, "the file is empty");
  return weld.mesh.build();
}

Eigen::Vector3d unit_normal(const TriMesh& m, Eigen::Index f) {
  const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0 && std::isfinite(len) ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

}  // namespace

TriMesh parse_stl(std::string_view bytes, std::string_view name, ReadWarnings* warnings) {
  // ASCII STL never holds a NUL byte; a binary one whose header starts with "solid" usually does.
  if (has_binary_size(bytes) || !starts_with_solid(bytes) || bytes.find('\0') != std::string_view::npos)
    return parse_binary(bytes, name);
  return parse_ascii(bytes, name, warnings);
}

std::string format_stl(const TriMesh& mesh, Encoding encoding) {
  if (encoding == Encoding::BinaryBE)
    throw InvalidInputError("binary STL is little endian by definition: there is no big-endian STL");
  std::string out;
  if (encoding == Encoding::Ascii) {
    out.reserve(mesh.face_count() * 256 + 64);
    out += "solid manikin\n";
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const Eigen::Vector3d n = unit_normal(mesh, f);
      out += "facet normal " + format_double(n.x()) + ' ' + format_double(n.y()) + ' ' + format_double(n.z()) +
             "\n  outer loop\n";
      for (int k = 0; k < 3; ++k) {
        const auto v = mesh.F(f, k);
        out += "    vertex " + format_double(mesh.V(v, 0)) + ' ' + format_double(mesh.V(v, 1)) + ' ' +
               format_double(mesh.V(v, 2)) + '\n';
      }
      out += "  endloop\nendfacet\n";
    }
    out += "endsolid manikin\n";
    return out;
  }
  if (mesh.face_count() > UINT32_MAX)
    throw InvalidInputError("binary STL holds at most 2^32 - 1 triangles; the mesh has " +
                            std::to_string(mesh.face_count()));
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(static_cast<float>(mesh.V(v, k))))
        throw InvalidInputError("vertex " + std::to_string(v) + " has a coordinate outside the float32 range "
                                "of binary STL (write ASCII STL or another format)");
  out.reserve(kPreambleBytes + mesh.face_count() * kTriangleBytes);
  // The header must not start with "solid", or readers that only look there take it for ASCII.
  std::string header = "binary STL written by manikin";
  header.resize(kHeaderBytes, ' ');
  out += header;
  append_value<uint32_t>(out, static_cast<uint32_t>(mesh.face_count()), false);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d n = unit_normal(mesh, f);
    for (int k = 0; k < 3; ++k) append_value<float>(out, static_cast<float>(n[k]), false);
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) append_value<float>(out, static_cast<float>(mesh.V(mesh.F(f, c), k)), false);
    append_value<uint16_t>(out, 0, false);
  }
  return out;
}

}  // namespace mnk::io
