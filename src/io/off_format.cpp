#include "io/off_format.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "io/mesh_builder.h"
#include "io/read_errors.h"
#include "io/text_scan.h"

namespace mnk::io {

namespace {

// The smallest vertex line ("0 0 0\n") and face line ("3 0 0 0\n").
constexpr uint64_t kMinVertexLine = 6;
constexpr uint64_t kMinFaceLine = 8;

// The next line that holds anything besides a comment, without the comment; false at the end.
bool next_content_line(LineReader& lines, std::string_view& line) {
  while (lines.next(line)) {
    const auto hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    std::string_view probe = line;
    if (!next_token(probe).empty()) return true;
  }
  return false;
}

// "OFF" with optional ST/C/N prefixes (texture coordinates, colours, normals per vertex).
bool is_off_keyword(std::string_view t, bool& unsupported) {
  unsupported = false;
  if (t.size() < 3 || t.substr(t.size() - 3) != "OFF") return false;
  std::string_view prefix = t.substr(0, t.size() - 3);
  if (prefix.substr(0, 2) == "ST") prefix.remove_prefix(2);
  if (!prefix.empty() && prefix.front() == 'C') prefix.remove_prefix(1);
  if (!prefix.empty() && prefix.front() == 'N') prefix.remove_prefix(1);
  if (!prefix.empty() && (prefix.front() == '4' || prefix.front() == 'n')) {
    unsupported = true;
    prefix.remove_prefix(1);
  }
  return prefix.empty();
}

}  // namespace

TriMesh parse_off(std::string_view bytes, std::string_view name) {
  LineReader lines(bytes);
  std::string_view line;
  if (!next_content_line(lines, line))
    fail_at_line(name, std::max<std::size_t>(1, lines.line_number()), "the file has no OFF header");
  const auto fail = [&](const std::string& what) { fail_at_line(name, lines.line_number(), what); };

  std::string_view rest = line;
  std::string_view t = next_token(rest);
  bool unsupported = false;
  if (is_off_keyword(t, unsupported)) {
    if (unsupported) fail("'" + std::string(t) + "' (4-D or n-D OFF) is not supported; only 3-D OFF is");
    t = next_token(rest);
    if (t == "BINARY") fail("binary OFF is not supported; only the text form is");
    if (t.empty()) {  // the counts are on the next line
      if (!next_content_line(lines, line)) fail("the file ends before the vertex and face counts");
      rest = line;
      t = next_token(rest);
    }
  }
  int64_t n_vertices = -1, n_faces = -1, n_edges = 0;
  const std::string_view tf = next_token(rest), te = next_token(rest);
  if (!parse_int64(t, n_vertices) || !parse_int64(tf, n_faces) || n_vertices < 0 || n_faces < 0 ||
      (!te.empty() && (!parse_int64(te, n_edges) || n_edges < 0)) || !next_token(rest).empty())
    fail("expected the counts 'VERTICES FACES [EDGES]' (non-negative integers)");
  // Refuse counts the remaining bytes cannot hold before reserving anything for them.
  const uint64_t remaining = bytes.size() - lines.offset();
  const uint64_t needed = saturating_add(min_bytes_for(static_cast<uint64_t>(n_vertices), kMinVertexLine),
                                         min_bytes_for(static_cast<uint64_t>(n_faces), kMinFaceLine));
  if (needed > remaining + 1)  // +1: the last line needs no newline
    fail("the header announces " + std::to_string(n_vertices) + " vertices and " + std::to_string(n_faces) +
         " faces, which need at least " + std::to_string(needed) + " bytes, but only " + std::to_string(remaining) +
         " follow");
  if (static_cast<uint64_t>(n_vertices) > kMaxMeshElements)
    fail("the file announces " + std::to_string(n_vertices) +
         " vertices; manikin addresses vertices with int32 indices (at most 2147483647)");

  MeshBuilder mesh;
  mesh.reserve(static_cast<std::size_t>(n_vertices), static_cast<std::size_t>(n_faces));
  for (int64_t v = 0; v < n_vertices; ++v) {
    if (!next_content_line(lines, line))
      fail("the file ends after " + std::to_string(v) + " of " + std::to_string(n_vertices) + " vertices (truncated?)");
    rest = line;
    double xyz[3];
    for (double& c : xyz) {
      const std::string_view tok = next_token(rest);
      if (tok.empty()) fail("vertex " + std::to_string(v) + " has fewer than 3 coordinates");
      if (!parse_double(tok, c)) fail("'" + std::string(tok) + "' is not a number");
      if (!std::isfinite(c)) fail("vertex " + std::to_string(v) + " has a non-finite coordinate");
    }
    mesh.add_vertex(xyz[0], xyz[1], xyz[2]);  // colours, normals or texture coordinates are skipped
  }
  std::vector<int32_t> polygon;
  for (int64_t f = 0; f < n_faces; ++f) {
    if (!next_content_line(lines, line))
      fail("the file ends after " + std::to_string(f) + " of " + std::to_string(n_faces) + " faces (truncated?)");
    rest = line;
    const std::string_view tn = next_token(rest);
    int64_t n = 0;
    if (!parse_int64(tn, n)) fail("'" + std::string(tn) + "' is not a corner count");
    if (n < 3) fail("face " + std::to_string(f) + " has " + std::to_string(n) + " corners, needs at least 3");
    if (!mesh.triangles_fit(static_cast<std::size_t>(std::min<int64_t>(n - 2, INT32_MAX))))
      fail("more than 2147483647 triangles (the int32 index limit)");
    polygon.clear();
    for (int64_t k = 0; k < n; ++k) {
      const std::string_view ti = next_token(rest);
      int64_t i = 0;
      if (ti.empty())
        fail("face " + std::to_string(f) + " announces " + std::to_string(n) + " corners but lists " + std::to_string(k));
      if (!parse_int64(ti, i)) fail("'" + std::string(ti) + "' is not a vertex index");
      if (i < 0 || i >= n_vertices)
        fail("face " + std::to_string(f) + " uses vertex index " + std::to_string(i) + ", outside [0, " +
             std::to_string(n_vertices) + ")");
      polygon.push_back(static_cast<int32_t>(i));
    }
    mesh.add_polygon(polygon.data(), polygon.size());  // a trailing colour is skipped
  }
  if (next_content_line(lines, line))
    fail("unexpected data after the " + std::to_string(n_faces) + " faces the header announces");
  return mesh.build();
}

std::string format_off(const TriMesh& mesh) {
  std::string out = "OFF\n" + std::to_string(mesh.vertex_count()) + ' ' + std::to_string(mesh.face_count()) + " 0\n";
  append_ascii_vertices_and_triangles(out, mesh);
  return out;
}

}  // namespace mnk::io
