// Reading glTF 2.0 files back (.glb, or .gltf with its buffer in a file beside it): the JSON and
// the binary buffer, and the values of an accessor. For checking what the writer made and for
// hosts that read manikin's files; not a general glTF importer (one buffer, no sparse accessors,
// no data URIs).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mnk::gltf {

struct Document {
  nlohmann::json json;
  std::string bin;  // buffers[0]
};

// ParseError for a malformed file (bad magic, chunk lengths, JSON), IoError when unreadable.
Document read_document(const std::string& path);

// The accessor's components as doubles (count x components), row by row; normalized integer
// accessors are not scaled. ParseError when it points outside its buffer view or buffer.
std::vector<double> accessor_values(const Document& doc, int accessor);

}  // namespace mnk::gltf
