// A small software rasterizer: orthographic front or side view of a triangle mesh with a
// z-buffer and flat Lambert shading, points drawn as dots, written as PNG (libpng).
// It exists so that people and reviewers can look at bodies and their landmarks.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/tri_mesh.h"

namespace mnk::render {

enum class View {
  Front = 0,  // looking along -Z at a body that faces +Z: its left (+X) on the image's right
  Side = 1,   // looking along -X from the body's left: its front (+Z) on the image's left
};

struct RenderOptions {
  View view = View::Front;
  int height = 800;  // pixels, in [16, 8192]; the width follows the mesh's aspect ratio
};

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3, row 0 at the top
};

// V #V by 3, F #F by 3 (Y up). dots: points (mm, same frame) drawn as red discs; those hidden
// behind the surface are drawn smaller and darker. Throws InvalidInputError for an empty mesh,
// a non-finite coordinate or a height outside its range.
Image render(const MatrixX3d& V, const MatrixX3i& F, const std::vector<Eigen::Vector3d>& dots,
             const RenderOptions& options);

// Writes an 8-bit RGB PNG; IoError when the file cannot be written.
void write_png(const Image& image, const std::string& path);

}  // namespace mnk::render
