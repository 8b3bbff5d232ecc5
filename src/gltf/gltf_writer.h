// glTF 2.0 files of a Scene: binary .glb (one file) or .gltf (JSON) with its buffer in a .bin
// file of the same stem beside it. Positions in metres (the scene is in mm), float32; normals
// unit float32; indices uint16 or uint32; JOINTS_0 uint8 or uint16 and WEIGHTS_0 float32 with
// the weights renormalized in float32; inverse bind matrices float32 MAT4.
#pragma once

#include <string>

#include "gltf/gltf_scene.h"

namespace mnk::gltf {

struct Encoded {
  nlohmann::json json;  // the glTF JSON; buffers[0] has no uri yet
  std::string bin;      // the binary buffer, padded to a multiple of 4 bytes
};

// Checks the scene (check_scene) and lays it out.
Encoded encode(const Scene& scene, const std::string& generator);

// A .glb file's bytes.
std::string format_glb(const Encoded& encoded);

// Writes .glb or .gltf (+ .bin) by the path's extension (any case); FormatError for other
// extensions, IoError when a file cannot be written.
void write_gltf(const Scene& scene, const std::string& path, const std::string& generator);

}  // namespace mnk::gltf
