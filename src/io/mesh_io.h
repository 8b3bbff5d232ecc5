// Reading and writing mesh files. Every reader validates counts against the bytes the file
// holds before allocating, and reports malformed input as ParseError with a line or byte offset.
#pragma once

#include <string>
#include <string_view>

#include "mesh/tri_mesh.h"

namespace mnk::io {

enum class Format { Auto = 0, Obj = 1, Ply = 2, Stl = 3, Off = 4 };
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

TriMesh read_mesh(const std::string& path, const ReadOptions& options = {});
void write_mesh(const TriMesh& mesh, const std::string& path, const WriteOptions& options = {});

// In-memory forms, used by the file functions above and by the fuzzers. `name` appears in
// error messages.
TriMesh parse_mesh(std::string_view bytes, Format format, std::string_view name = "<memory>");
std::string format_mesh(const TriMesh& mesh, Format format, Encoding encoding);

// Whole-file helpers shared by the formats; IoError says which path and why.
std::string read_file_bytes(const std::string& path);
void write_file_bytes(const std::string& path, std::string_view bytes);

}  // namespace mnk::io
