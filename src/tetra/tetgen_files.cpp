#include "tetra/tetgen_files.h"

#include <filesystem>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"
#include "io/text_scan.h"

namespace mnk::tetra {

namespace {

using io::format_double;

// The lines of a TetGen file with comments ('#' to the end of the line) and blank lines
// dropped, each split into tokens, with its line number for messages.
class TableReader {
 public:
  TableReader(std::string_view bytes, std::string_view name) : lines_(bytes), name_(name) {}

  // The next non-blank line's tokens; ParseError at the end of the file (`what` says what was
  // expected there).
  const std::vector<std::string_view>& next(const char* what) {
    std::string_view line;
    while (lines_.next(line)) {
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) line = line.substr(0, hash);
      tokens_.clear();
      for (std::string_view t = io::next_token(line); !t.empty(); t = io::next_token(line)) tokens_.push_back(t);
      if (!tokens_.empty()) return tokens_;
    }
    fail(std::string("ends before ") + what);
  }

  int64_t integer(std::size_t i, const char* what) const {
    int64_t v = 0;
    if (i >= tokens_.size() || !io::parse_int64(tokens_[i], v)) fail(std::string("expected ") + what);
    return v;
  }
  double real(std::size_t i, const char* what) const {
    double v = 0;
    if (i >= tokens_.size() || !io::parse_double(tokens_[i], v)) fail(std::string("expected ") + what);
    return v;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(std::string(name_) + ":" + std::to_string(lines_.line_number()) + ": " + message);
  }

 private:
  io::LineReader lines_;
  std::string_view name_;
  std::vector<std::string_view> tokens_;
};

// The row count of a table header, bounded by what the file could hold (a row is at least
// `min_row_bytes`), so that a corrupt header cannot make us allocate gigabytes.
Eigen::Index checked_count(const TableReader& r, int64_t n, std::size_t bytes, std::size_t min_row_bytes) {
  if (n < 0 || n > INT32_MAX || static_cast<uint64_t>(n) > bytes / min_row_bytes + 1)
    r.fail("count " + std::to_string(n) + " does not fit the file");
  return static_cast<Eigen::Index>(n);
}

template <int Cols>
Eigen::Matrix<int32_t, Eigen::Dynamic, Cols, Eigen::RowMajor> parse_index_table(
    std::string_view bytes, std::string_view name, int first_index, int corners_field, const char* what) {
  TableReader r(bytes, name);
  r.next("the header");
  const Eigen::Index n = checked_count(r, r.integer(0, "the row count"), bytes.size(), 2 * Cols + 2);
  if (corners_field > 0 && r.integer(1, "the corner count") != Cols)
    r.fail(std::string(what) + " with " + std::to_string(r.integer(1, "")) + " corners; only " +
           std::to_string(Cols) + " are supported");
  Eigen::Matrix<int32_t, Eigen::Dynamic, Cols, Eigen::RowMajor> M(n, Cols);
  for (Eigen::Index i = 0; i < n; ++i) {
    r.next(what);
    for (int c = 0; c < Cols; ++c) {
      const int64_t v = r.integer(1 + c, "a node index") - first_index;
      if (v < 0 || v > INT32_MAX) r.fail("node index out of range");
      M(i, c) = static_cast<int32_t>(v);
    }
  }
  return M;
}

}  // namespace

std::string format_smesh(const TriMesh& surface) {
  std::string out;
  out.reserve(surface.vertex_count() * 60 + surface.face_count() * 30);
  out += "# manikin surface: " + std::to_string(surface.vertex_count()) + " nodes, " +
         std::to_string(surface.face_count()) + " triangles\n";
  out += std::to_string(surface.vertex_count()) + " 3 0 0\n";
  for (Eigen::Index v = 0; v < surface.V.rows(); ++v)
    out += std::to_string(v) + ' ' + format_double(surface.V(v, 0)) + ' ' + format_double(surface.V(v, 1)) +
           ' ' + format_double(surface.V(v, 2)) + '\n';
  out += std::to_string(surface.face_count()) + " 0\n";
  for (Eigen::Index f = 0; f < surface.F.rows(); ++f)
    out += "3 " + std::to_string(surface.F(f, 0)) + ' ' + std::to_string(surface.F(f, 1)) + ' ' +
           std::to_string(surface.F(f, 2)) + '\n';
  out += "0\n0\n";  // no holes, no regional attributes
  return out;
}

MatrixX3d parse_node(std::string_view bytes, std::string_view name, int& first_index) {
  TableReader r(bytes, name);
  r.next("the header");
  const Eigen::Index n = checked_count(r, r.integer(0, "the node count"), bytes.size(), 8);
  if (r.integer(1, "the dimension") != 3) r.fail("only 3-D nodes are supported");
  MatrixX3d V(n, 3);
  first_index = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    r.next("a node");
    const int64_t index = r.integer(0, "a node number");
    if (i == 0) {
      if (index != 0 && index != 1) r.fail("the first node is numbered " + std::to_string(index) + ", not 0 or 1");
      first_index = static_cast<int>(index);
    }
    if (index != i + first_index) r.fail("node " + std::to_string(index) + " is out of order");
    for (int c = 0; c < 3; ++c) V(i, c) = r.real(1 + c, "a coordinate");
  }
  return V;
}

MatrixX4i parse_ele(std::string_view bytes, std::string_view name, int first_index) {
  return parse_index_table<4>(bytes, name, first_index, 1, "a tetrahedron");
}

MatrixX3i parse_face(std::string_view bytes, std::string_view name, int first_index) {
  return parse_index_table<3>(bytes, name, first_index, 0, "a face");
}

TetMesh read_tetgen(const std::string& base) {
  TetMesh mesh;
  int first = 0;
  const std::string node = base + ".node", ele = base + ".ele", face = base + ".face";
  mesh.V = parse_node(io::read_file_bytes(node), node, first);
  mesh.T = parse_ele(io::read_file_bytes(ele), ele, first);
  if (std::filesystem::exists(face)) mesh.boundary = parse_face(io::read_file_bytes(face), face, first);
  check_tet_mesh(mesh);
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t)
    if (tet_signed_volume6(mesh, t) < 0) std::swap(mesh.T(t, 2), mesh.T(t, 3));
  return mesh;
}

void write_tetgen(const TetMesh& mesh, const std::string& base) {
  std::string node = std::to_string(mesh.V.rows()) + " 3 0 0\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    node += std::to_string(v) + ' ' + format_double(mesh.V(v, 0)) + ' ' + format_double(mesh.V(v, 1)) + ' ' +
            format_double(mesh.V(v, 2)) + '\n';
  std::string ele = std::to_string(mesh.T.rows()) + " 4 0\n";
  for (Eigen::Index t = 0; t < mesh.T.rows(); ++t)
    ele += std::to_string(t) + ' ' + std::to_string(mesh.T(t, 0)) + ' ' + std::to_string(mesh.T(t, 1)) + ' ' +
           std::to_string(mesh.T(t, 2)) + ' ' + std::to_string(mesh.T(t, 3)) + '\n';
  std::string face = std::to_string(mesh.boundary.rows()) + " 0\n";
  for (Eigen::Index f = 0; f < mesh.boundary.rows(); ++f)
    face += std::to_string(f) + ' ' + std::to_string(mesh.boundary(f, 0)) + ' ' +
            std::to_string(mesh.boundary(f, 1)) + ' ' + std::to_string(mesh.boundary(f, 2)) + '\n';
  io::write_file_bytes(base + ".node", node);
  io::write_file_bytes(base + ".ele", ele);
  io::write_file_bytes(base + ".face", face);
}

std::string format_vtk(const TetMesh& mesh) {
  const auto nt = mesh.T.rows();
  std::string out = "# vtk DataFile Version 3.0\nmanikin tetrahedral mesh\nASCII\nDATASET UNSTRUCTURED_GRID\n";
  out += "POINTS " + std::to_string(mesh.V.rows()) + " double\n";
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    out += format_double(mesh.V(v, 0)) + ' ' + format_double(mesh.V(v, 1)) + ' ' + format_double(mesh.V(v, 2)) + '\n';
  out += "CELLS " + std::to_string(nt) + ' ' + std::to_string(5 * nt) + '\n';
  for (Eigen::Index t = 0; t < nt; ++t)
    out += "4 " + std::to_string(mesh.T(t, 0)) + ' ' + std::to_string(mesh.T(t, 1)) + ' ' +
           std::to_string(mesh.T(t, 2)) + ' ' + std::to_string(mesh.T(t, 3)) + '\n';
  out += "CELL_TYPES " + std::to_string(nt) + '\n';
  for (Eigen::Index t = 0; t < nt; ++t) out += "10\n";
  return out;
}

void write_vtk(const TetMesh& mesh, const std::string& path) { io::write_file_bytes(path, format_vtk(mesh)); }

}  // namespace mnk::tetra
