// TetGen's plain-text file formats (.smesh in; .node, .ele, .face out), and the legacy VTK
// unstructured grid FE pre-processors read. Files are written with the shortest exact decimal
// form of each double, so TetGen sees exactly the surface it was given.
#pragma once

#include <string>
#include <string_view>

#include "mesh/tri_mesh.h"
#include "tetra/tet_mesh.h"

namespace mnk::tetra {

// A surface as a TetGen .smesh (nodes numbered from 0, one triangular facet per face).
std::string format_smesh(const TriMesh& surface);

// Parsers of TetGen output; `name` is used in ParseError messages ("name:LINE: ..."). Indices
// may start at 0 or 1 (the first node's number says which, as TetGen does); they are returned
// 0-based. Attributes and boundary markers are skipped.
MatrixX3d parse_node(std::string_view bytes, std::string_view name, int& first_index);
MatrixX4i parse_ele(std::string_view bytes, std::string_view name, int first_index);
MatrixX3i parse_face(std::string_view bytes, std::string_view name, int first_index);

// Reads base.node, base.ele and, when present, base.face; orients every tet positively.
TetMesh read_tetgen(const std::string& base);

// Writes base.node, base.ele and base.face (0-based, as TetGen's -z writes them).
void write_tetgen(const TetMesh& mesh, const std::string& base);

// Legacy VTK (ASCII, version 3.0) UNSTRUCTURED_GRID with VTK_TETRA cells (type 10).
std::string format_vtk(const TetMesh& mesh);
void write_vtk(const TetMesh& mesh, const std::string& path);

}  // namespace mnk::tetra
