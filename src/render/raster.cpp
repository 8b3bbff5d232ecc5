#include "render/raster.h"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "core/error.h"
#include "io/atomic_file.h"

namespace mnk::render {

namespace {

// Screen coordinates: (right, up, towards the viewer).
Eigen::Vector3d to_view(const Eigen::Vector3d& p, View v) {
  return v == View::Front ? Eigen::Vector3d(p.x(), p.y(), p.z()) : Eigen::Vector3d(-p.z(), p.y(), p.x());
}

}  // namespace

Image render(const MatrixX3d& V, const MatrixX3i& F, const std::vector<Eigen::Vector3d>& dots,
             const RenderOptions& o) {
  if (V.rows() == 0 || F.rows() == 0) throw InvalidInputError("render: the mesh is empty");
  if (!V.allFinite()) throw InvalidInputError("render: the mesh has non-finite coordinates");
  if (o.height < 16 || o.height > 8192) throw InvalidInputError("render: height must be in [16, 8192] pixels");
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows()) throw InvalidInputError("render: face index out of range");

  MatrixX3d S(V.rows(), 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i) S.row(i) = to_view(V.row(i).transpose(), o.view).transpose();
  const Eigen::RowVector3d lo = S.colwise().minCoeff(), hi = S.colwise().maxCoeff();
  const double margin = 0.04 * std::max(hi.x() - lo.x(), hi.y() - lo.y()) + 1e-9;
  const double span_y = hi.y() - lo.y() + 2 * margin, span_x = hi.x() - lo.x() + 2 * margin;
  const double scale = (o.height - 1) / span_y;
  Image img;
  img.height = o.height;
  img.width = std::max(16, static_cast<int>(std::ceil(span_x * scale)) + 1);
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 255);
  std::vector<double> depth(static_cast<std::size_t>(img.width) * img.height, -std::numeric_limits<double>::infinity());
  auto px = [&](const Eigen::Vector3d& s) {
    return Eigen::Vector3d((s.x() - lo.x() + margin) * scale, (hi.y() + margin - s.y()) * scale, s.z());
  };

  const Eigen::Vector3d light = Eigen::Vector3d(-0.3, 0.5, 1.0).normalized();  // from the viewer, up-left
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = S.row(F(f, 0)), b = S.row(F(f, 1)), c = S.row(F(f, 2));
    Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() == 0) continue;
    n.normalize();
    const double shade = 0.2 + 0.8 * std::abs(n.dot(light));
    const uint8_t col[3] = {static_cast<uint8_t>(225 * shade), static_cast<uint8_t>(200 * shade),
                            static_cast<uint8_t>(180 * shade)};
    const Eigen::Vector3d pa = px(a), pb = px(b), pc = px(c);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({pa.x(), pb.x(), pc.x()}))));
    const int x1 = std::min(img.width - 1, static_cast<int>(std::ceil(std::max({pa.x(), pb.x(), pc.x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({pa.y(), pb.y(), pc.y()}))));
    const int y1 = std::min(img.height - 1, static_cast<int>(std::ceil(std::max({pa.y(), pb.y(), pc.y()}))));
    const double area = (pb.x() - pa.x()) * (pc.y() - pa.y()) - (pb.y() - pa.y()) * (pc.x() - pa.x());
    if (std::abs(area) < 1e-12) continue;
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const double qx = x + 0.5, qy = y + 0.5;
        const double w0 = ((pb.x() - qx) * (pc.y() - qy) - (pb.y() - qy) * (pc.x() - qx)) / area;
        const double w1 = ((pc.x() - qx) * (pa.y() - qy) - (pc.y() - qy) * (pa.x() - qx)) / area;
        const double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double z = w0 * pa.z() + w1 * pb.z() + w2 * pc.z();
        const std::size_t i = static_cast<std::size_t>(y) * img.width + x;
        if (z <= depth[i]) continue;
        depth[i] = z;
        std::copy(col, col + 3, &img.rgb[i * 3]);
      }
  }

  // Hidden dots first, so that a visible dot is never covered by one behind the surface.
  const int radius = std::max(2, o.height / 220);
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& d : dots) {
      const Eigen::Vector3d p = px(to_view(d, o.view));
      const int cx = static_cast<int>(p.x()), cy = static_cast<int>(p.y());
      if (cx < 0 || cy < 0 || cx >= img.width || cy >= img.height) continue;
      const bool visible = p.z() >= depth[static_cast<std::size_t>(cy) * img.width + cx] - 3.0;  // mm
      if (visible != (pass == 1)) continue;
      const int r = visible ? radius : std::max(1, radius / 2);
      const uint8_t col[3] = {static_cast<uint8_t>(visible ? 220 : 120), 0, static_cast<uint8_t>(visible ? 30 : 60)};
      for (int y = cy - r; y <= cy + r; ++y)
        for (int x = cx - r; x <= cx + r; ++x)
          if (x >= 0 && y >= 0 && x < img.width && y < img.height && (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r)
            std::copy(col, col + 3, &img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3]);
    }
  return img;
}

namespace {

// libpng's output: the bytes of the file, kept in memory until they are complete.
void append_png_bytes(png_structp png, png_bytep data, png_size_t size) {
  try {
    static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
  } catch (...) {
    png_error(png, "out of memory");  // longjmps: no exception may cross libpng's C frames
  }
}

void flush_nothing(png_structp) {}

}  // namespace

// Encoded in memory, then written whole (io/atomic_file.h): a kill or a full disk leaves the
// old image or none at `path`, never a truncated one.
void write_png(const Image& image, const std::string& path) {
  // On the heap: the pointer is not changed after setjmp, so it is still valid after a longjmp.
  const auto bytes = std::make_unique<std::string>();
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw IoError("libpng could not start writing " + path);
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw IoError("libpng failed writing " + path);
  }
  png_set_write_fn(png, bytes.get(), &append_png_bytes, &flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 9);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&image.rgb[static_cast<std::size_t>(y) * image.width * 3]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  io::write_file_atomically(path, *bytes);
}

}  // namespace mnk::render
