#include "io/obj_format.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/error.h"
#include "io/mesh_builder.h"
#include "io/read_errors.h"
#include "io/text_scan.h"

namespace mnk::io {

namespace {

// Resolves a 1-based or negative (relative) OBJ index against `count` elements so far.
int64_t resolve_index(int64_t raw, std::size_t count, std::string_view name, std::size_t line,
                      const char* kind) {
  const auto n = static_cast<int64_t>(count);
  int64_t idx = raw > 0 ? raw - 1 : n + raw;
  if (raw == 0 || idx < 0 || idx >= n)
    fail_at_line(name, line, std::string(kind) + " index " + std::to_string(raw) + " is out of range (" +
                         std::to_string(n) + " defined so far)");
  return idx;
}

}  // namespace

TriMesh parse_obj(std::string_view bytes, std::string_view name) {
  MeshBuilder builder;
  std::vector<int32_t> labels;
  std::vector<std::string> label_names;
  std::unordered_map<std::string, int32_t> label_index;
  int32_t current_label = -1;
  std::size_t n_texcoords = 0, n_normals = 0;

  LineReader lines(bytes);
  std::string_view line;
  std::vector<int32_t> polygon;
  while (lines.next(line)) {
    const std::size_t ln = lines.line_number();
    std::string_view rest = line;
    const std::string_view key = next_token(rest);
    if (key.empty() || key.front() == '#') continue;
    if (key == "v") {
      double xyz[3];
      for (double& c : xyz) {
        const std::string_view t = next_token(rest);
        if (t.empty()) fail_at_line(name, ln, "vertex has fewer than 3 coordinates");
        if (!parse_double(t, c)) fail_at_line(name, ln, "'" + std::string(t) + "' is not a number");
        if (!std::isfinite(c)) fail_at_line(name, ln, "vertex coordinate is not finite");
      }
      if (!builder.vertices_fit()) fail_at_line(name, ln, "more than 2147483647 vertices (the int32 index limit)");
      builder.add_vertex(xyz[0], xyz[1], xyz[2]);  // optional w or colours are ignored
    } else if (key == "vt") {
      ++n_texcoords;
    } else if (key == "vn") {
      ++n_normals;
    } else if (key == "f") {
      polygon.clear();
      for (std::string_view t = next_token(rest); !t.empty(); t = next_token(rest)) {
        // v, v/vt, v//vn or v/vt/vn
        std::string_view parts[3];
        int np = 0;
        std::size_t start = 0;
        for (std::size_t i = 0; i <= t.size(); ++i)
          if (i == t.size() || t[i] == '/') {
            if (np == 3) fail_at_line(name, ln, "face corner '" + std::string(t) + "' has too many '/'");
            parts[np++] = t.substr(start, i - start);
            start = i + 1;
          }
        int64_t raw = 0;
        if (!parse_int64(parts[0], raw))
          fail_at_line(name, ln, "face corner '" + std::string(t) + "' has no valid vertex index");
        // In range of the vertex count, which vertices_fit keeps within int32.
        polygon.push_back(static_cast<int32_t>(resolve_index(raw, builder.vertex_count(), name, ln, "vertex")));
        if (np >= 2 && !parts[1].empty()) {
          if (!parse_int64(parts[1], raw)) fail_at_line(name, ln, "bad texture index in '" + std::string(t) + "'");
          resolve_index(raw, n_texcoords, name, ln, "texture coordinate");
        }
        if (np == 3 && !parts[2].empty()) {
          if (!parse_int64(parts[2], raw)) fail_at_line(name, ln, "bad normal index in '" + std::string(t) + "'");
          resolve_index(raw, n_normals, name, ln, "normal");
        }
      }
      if (polygon.size() < 3)
        fail_at_line(name, ln, "face has " + std::to_string(polygon.size()) + " corners, needs at least 3");
      if (!builder.triangles_fit(polygon.size() - 2))
        fail_at_line(name, ln, "more than 2147483647 triangles (the int32 index limit)");
      const std::size_t added = builder.add_polygon(polygon.data(), polygon.size());
      labels.insert(labels.end(), added, current_label);
    } else if (key == "g" || key == "o") {
      const std::string_view group = next_token(rest);  // first name of a multi-name group
      if (group.empty()) {
        current_label = -1;
        continue;
      }
      const std::string g(group);
      auto it = label_index.find(g);
      if (it == label_index.end()) {
        it = label_index.emplace(g, static_cast<int32_t>(label_names.size())).first;
        label_names.push_back(g);
      }
      current_label = it->second;
    }
    // Other statements (usemtl, mtllib, s, l, p, vp, ...) do not affect the triangle mesh.
  }
  // OBJ has no header that could say "0 vertices on purpose": a file without any vertex is an
  // empty or lost file (a failed download, a crashed exporter), not a mesh.
  if (builder.vertex_count() == 0)
    fail_at_line(name, 1, bytes.empty() ? "the file is empty (0 bytes)" : "the file defines no vertices (empty?)");
  TriMesh mesh = builder.build();
  // Faces outside every group are unlabelled (-1); a file whose groups are all unnamed has no labels.
  if (!label_names.empty()) {
    mesh.face_labels = std::move(labels);
    mesh.label_names = std::move(label_names);
  }
  return mesh;
}

std::string format_obj(const TriMesh& mesh) {
  std::string out;
  out.reserve(mesh.vertex_count() * 64 + mesh.face_count() * 24);
  out += "# written by manikin\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
    out += "v ";
    out += format_double(mesh.V(v, 0));
    out += ' ';
    out += format_double(mesh.V(v, 1));
    out += ' ';
    out += format_double(mesh.V(v, 2));
    out += '\n';
  }
  for (const auto& name : mesh.label_names)
    if (name.empty() || std::any_of(name.begin(), name.end(), [](char c) { return is_space(c) || c == '\n'; }))
      throw InvalidInputError("face label '" + name + "' cannot be an OBJ group name: it is empty or has whitespace");
  // Declare every group once, in label order, so that label indices survive a round trip (also
  // of groups without faces). A reader is then in the last declared group, or in none.
  for (const auto& name : mesh.label_names) out += "g " + name + "\n";
  int32_t current = static_cast<int32_t>(mesh.label_names.size()) - 1;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int32_t label = mesh.face_labels.empty() ? -1 : mesh.face_labels[f];
    if (label != current) {
      current = label;
      out += current >= 0 ? "g " + mesh.label_names[current] + "\n" : std::string("g\n");
    }
    out += "f " + std::to_string(mesh.F(f, 0) + 1) + ' ' + std::to_string(mesh.F(f, 1) + 1) + ' ' +
           std::to_string(mesh.F(f, 2) + 1) + '\n';
  }
  return out;
}

}  // namespace mnk::io
