// Reading and writing mesh files (OBJ, PLY, STL, OFF). Every reader checks the counts a file
// announces against the bytes it holds before allocating, refuses meshes beyond the int32 index
// range, and reports malformed input as ParseError with a line ("name:LINE: ...") or a byte
// offset ("name: byte N: ..."). Reading the format back gives exactly the mesh written, except
// that only OBJ keeps face labels, STL welds equal positions and drops unused vertices, and
// binary STL stores float32 (see stl_format.h).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::io {

enum class Format { Auto = 0, Obj = 1, Ply = 2, Stl = 3, Off = 4 };
// Default: ASCII for OBJ and OFF, binary little endian for PLY and STL. OBJ and OFF exist only
// as text, STL only as ASCII or little endian: other combinations are InvalidInputError.
enum class Encoding { Default = 0, Ascii = 1, BinaryLE = 2, BinaryBE = 3 };

struct ReadOptions {
  Format format = Format::Auto;
  std::string group;  // OBJ: keep only this group's faces; empty keeps all
};

struct WriteOptions {
  Format format = Format::Auto;
  Encoding encoding = Encoding::Default;
};

// The format named by a path's extension (case-insensitive); FormatError when unknown.
Format format_from_path(const std::string& path);

// What a reader accepted but a user should know ("name:LINE: what"), when the caller asks.
using ReadWarnings = std::vector<std::string>;

TriMesh read_mesh(const std::string& path, const ReadOptions& options = {}, ReadWarnings* warnings = nullptr);
void write_mesh(const TriMesh& mesh, const std::string& path, const WriteOptions& options = {});

// In-memory forms, used by the file functions above and by the fuzzers. `name` appears in
// error messages.
TriMesh parse_mesh(std::string_view bytes, Format format, std::string_view name = "<memory>",
                   ReadWarnings* warnings = nullptr);
std::string format_mesh(const TriMesh& mesh, Format format, Encoding encoding);

// Whole-file helpers shared by the formats; IoError says which path and why. Writing is
// atomic (io/atomic_file.h): `path` holds either its old bytes or all of the new ones.
std::string read_file_bytes(const std::string& path);
void write_file_bytes(const std::string& path, std::string_view bytes);

}  // namespace mnk::io
