#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"
#include "render/raster.h"
#include "support/child_process.h"
#include "support/test_data.h"

namespace {

using namespace mnk::render;

int count(const Image& img, bool (*pred)(const uint8_t*)) {
  int n = 0;
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) n += pred(&img.rgb[i]);
  return n;
}

bool is_background(const uint8_t* p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }
bool is_red(const uint8_t* p) { return p[0] > 200 && p[1] == 0; }

TEST(Render, SphereCoversItsDiscAndIsShaded) {
  const auto m = mnk::test::icosphere(4, 100);
  const Image img = render(m.V, m.F, {}, RenderOptions{View::Front, 400});
  ASSERT_EQ(img.height, 400);
  EXPECT_EQ(img.width, 400);  // square bounding box
  // The disc's share of the image: pi r^2 / (2r + margins)^2.
  const double scale = 399.0 / (200 * 1.08);
  const double disc = M_PI * std::pow(100 * scale, 2);
  const int covered = img.width * img.height - count(img, is_background);
  EXPECT_NEAR(covered, disc, 0.02 * disc);
  // Lambert shading: the centre (facing the light) is brighter than the rim.
  const auto at = [&](int x, int y) { return img.rgb[(static_cast<std::size_t>(y) * img.width + x) * 3]; };
  EXPECT_GT(at(200, 200), at(200 + static_cast<int>(95 * scale), 200));
}

TEST(Render, SideViewSeesTheProfile) {
  // An ellipsoid 400 wide (x), 600 high, 200 deep (z): the front view is twice as wide, margins aside.
  mnk::TriMesh box = mnk::test::icosphere(2, 1);
  box.V.col(0) *= 200;
  box.V.col(1) *= 300;
  box.V.col(2) *= 100;
  const Image front = render(box.V, box.F, {}, RenderOptions{View::Front, 300});
  const Image side = render(box.V, box.F, {}, RenderOptions{View::Side, 300});
  const double margin = 0.04 * 600;  // 4% of the largest extent on each side
  EXPECT_NEAR(static_cast<double>(front.width) / side.width, (400 + 2 * margin) / (200 + 2 * margin), 0.02);
}

TEST(Render, VisibleDotsAreRedAndHiddenOnesSmaller) {
  const auto m = mnk::test::icosphere(4, 100);
  const Image front_dot = render(m.V, m.F, {{0, 0, 100}}, RenderOptions{View::Front, 400});
  const Image back_dot = render(m.V, m.F, {{0, 0, -100}}, RenderOptions{View::Front, 400});
  const int visible = count(front_dot, is_red), hidden = count(back_dot, is_red);
  EXPECT_GT(visible, 0);
  EXPECT_EQ(hidden, 0);  // hidden dots are dark, not red
  EXPECT_GT(count(back_dot, [](const uint8_t* p) { return p[0] == 120 && p[1] == 0; }), 0);
}

TEST(Render, WritesAPng) {
  const auto m = mnk::test::icosphere(2, 1);
  const std::string path = testing::TempDir() + "/manikin_render_test.png";
  write_png(render(m.V, m.F, {}, RenderOptions{View::Front, 64}), path);
  const std::string bytes = mnk::io::read_file_bytes(path);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  std::remove(path.c_str());
  EXPECT_THROW(write_png(render(m.V, m.F, {}, {}), "/nonexistent-dir/x.png"), mnk::IoError);
}

// The image is written whole: a disk that is full halfway (a file size limit below the PNG's
// size, in a child) is an IoError naming the path and leaves the old file as it was.
TEST(Render, AFullDiskLeavesTheOldImage) {
  const auto m = mnk::test::icosphere(4, 100);
  const Image img = render(m.V, m.F, {}, RenderOptions{View::Front, 400});
  const std::string dir = testing::TempDir() + "/manikin_render_full_disk";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/image.png";
  mnk::io::write_file_bytes(path, "an earlier image");
  write_png(img, dir + "/whole.png");
  ASSERT_GT(std::filesystem::file_size(dir + "/whole.png"), 2048u);  // over the limit below
  std::filesystem::remove(dir + "/whole.png");
  const int status = mnk::test::in_child([&] {
    ::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing the child
    const rlimit lim{1024, 1024};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) return 97;
    try {
      write_png(img, path);
    } catch (const mnk::IoError& e) {
      const std::string why = e.what();
      return why.find(path) != std::string::npos && why.find("File too large") != std::string::npos ? 0 : 2;
    }
    return 1;
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  EXPECT_EQ(mnk::io::read_file_bytes(path), "an earlier image");
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::directory_iterator(dir)) left.push_back(e.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{"image.png"});
  std::filesystem::remove_all(dir);
}

TEST(Render, BadInputIsRejected) {
  const auto m = mnk::test::icosphere(1, 1);
  EXPECT_THROW(render(mnk::MatrixX3d(0, 3), mnk::MatrixX3i(0, 3), {}, {}), mnk::InvalidInputError);
  EXPECT_THROW(render(m.V, m.F, {}, RenderOptions{View::Front, 4}), mnk::InvalidInputError);
  mnk::MatrixX3d V = m.V;
  V(0, 0) = NAN;
  EXPECT_THROW(render(V, m.F, {}, {}), mnk::InvalidInputError);
}

}  // namespace
