#include "io/mesh_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/obj_format.h"
#include "io/off_format.h"
#include "io/ply_format.h"
#include "io/stl_format.h"

namespace mnk::io {

Format format_from_path(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    throw FormatError("cannot tell the mesh format of '" + path +
                      "': it has no extension (use .obj, .ply, .stl or .off, or name the format)");
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "obj") return Format::Obj;
  if (ext == "ply") return Format::Ply;
  if (ext == "stl") return Format::Stl;
  if (ext == "off") return Format::Off;
  throw FormatError("unknown mesh file extension '." + ext + "' in '" + path +
                    "' (supported: .obj, .ply, .stl, .off)");
}

namespace {
struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;
}  // namespace

std::string read_file_bytes(const std::string& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw IoError("cannot open '" + path + "' for reading: " + std::strerror(errno));
  std::string bytes;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) bytes.append(buf, n);
  if (std::ferror(f.get())) throw IoError("error while reading '" + path + "': " + std::strerror(errno));
  return bytes;
}

void write_file_bytes(const std::string& path, std::string_view bytes) { write_file_atomically(path, bytes); }

TriMesh parse_mesh(std::string_view bytes, Format format, std::string_view name, ReadWarnings* warnings) {
  switch (format) {
    case Format::Obj: return parse_obj(bytes, name);
    case Format::Ply: return parse_ply(bytes, name);
    case Format::Stl: return parse_stl(bytes, name, warnings);
    case Format::Off: return parse_off(bytes, name);
    case Format::Auto: break;
  }
  throw InvalidInputError("parse_mesh needs a concrete format for " + std::string(name) +
                          " (Auto is resolved from a file name by read_mesh)");
}

namespace {

// Text formats have only the ASCII encoding; a binary request for them is a caller error.
void require_text(Encoding encoding, const char* format) {
  if (encoding != Encoding::Default && encoding != Encoding::Ascii)
    throw InvalidInputError(std::string(format) + " is a text format: only the ASCII encoding exists");
}

}  // namespace

std::string format_mesh(const TriMesh& mesh, Format format, Encoding encoding) {
  check_indices_and_finite(mesh);
  switch (format) {
    case Format::Obj:
      require_text(encoding, "OBJ");
      return format_obj(mesh);
    case Format::Off:
      require_text(encoding, "OFF");
      return format_off(mesh);
    case Format::Ply: return format_ply(mesh, encoding == Encoding::Default ? Encoding::BinaryLE : encoding);
    case Format::Stl: return format_stl(mesh, encoding == Encoding::Default ? Encoding::BinaryLE : encoding);
    case Format::Auto: break;
  }
  throw InvalidInputError("format_mesh needs a concrete format (Auto is resolved from a file name by write_mesh)");
}

TriMesh read_mesh(const std::string& path, const ReadOptions& options, ReadWarnings* warnings) {
  const Format format = options.format == Format::Auto ? format_from_path(path) : options.format;
  TriMesh mesh = parse_mesh(read_file_bytes(path), format, path, warnings);
  if (!options.group.empty()) {
    if (format != Format::Obj)
      throw InvalidInputError("selecting a group needs an OBJ file; '" + path + "' is not one");
    mesh = extract_label(mesh, options.group);
  }
  return mesh;
}

void write_mesh(const TriMesh& mesh, const std::string& path, const WriteOptions& options) {
  const Format format = options.format == Format::Auto ? format_from_path(path) : options.format;
  write_file_bytes(path, format_mesh(mesh, format, options.encoding));
}

}  // namespace mnk::io
