#include <gtest/gtest.h>

#include "core/error.h"
#include "makehuman/proxy_binding.h"
#include "makehuman/target_library.h"
#include "scan/point_tree.h"
#include "support/test_data.h"

namespace mnk::makehuman {
namespace {

TEST(ProxyBinding, ParsesReferencesAndScales) {
  const char* text =
      "# comment\nname tiny\nx_scale 0 1 2.0\ny_scale 0 2 1.0\nz_scale 1 2 1.0\nverts 0\n 0 1 2 0.5 0.25 0.25 0.1 0 0\n2\n";
  const ProxyBinding p = parse_proxy(text, "tiny.proxy", 3);
  ASSERT_EQ(p.refs.size(), 2u);
  MatrixX3d B(3, 3);
  B << 0, 0, 0, 4, 0, 1, 0, 2, 3;
  const MatrixX3d P = deform_proxy(p, B);
  // s_x = |0 - 4| / 2 = 2: the offset 0.1 becomes 0.2.
  EXPECT_NEAR(P(0, 0), 0.25 * 4 + 0.2, 1e-12);
  EXPECT_NEAR(P(1, 1), 2.0, 1e-12);
}

TEST(ProxyBinding, RefusesBadLines) {
  EXPECT_THROW(parse_proxy("verts 0\n0 1 2 0.5\n", "p", 3), ParseError);
  EXPECT_THROW(parse_proxy("verts 0\n0 1 7 0.5 0.25 0.25 0 0 0\n", "p", 3), InvalidInputError);
  EXPECT_THROW(parse_proxy("x_scale 0 1 0\nverts 0\n0\n", "p", 3), ParseError);
  EXPECT_THROW(parse_proxy("name nothing\n", "p", 3), ParseError);
}

TEST(ProxyBinding, StagedProxiesFollowTheBaseBody) {
  const std::string dir = test::shared_dir() + "/data/makehuman-proxies";
  const TargetLibrary lib(test::shared_dir() + "/data/makehuman-hm08", {});
  for (const char* stem : {"proxy741", "male_muscle_13290", "female_muscle_13442"}) {
    SCOPED_TRACE(stem);
    const ProxyBinding p = load_proxy(dir, stem, static_cast<int32_t>(kBodyVertexCount));
    const MatrixX3d P = deform_proxy(p, lib.body().V);
    EXPECT_EQ(P.rows(), p.mesh.V.rows());
    // Deformed with the base body, the proxy lies on it: mean distance to the nearest body
    // vertex below 1 cm (0.1 dm; quads are 1 to 2 cm wide), none farther than 3.5 cm.
    const mnk::scan::PointTree tree(lib.body().V);
    double sum = 0, worst = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      double d2 = 0;
      tree.nearest(P.row(i).transpose(), &d2);
      sum += std::sqrt(d2);
      worst = std::max(worst, std::sqrt(d2));
    }
    EXPECT_LT(sum / static_cast<double>(P.rows()), 0.1);
    EXPECT_LT(worst, 0.35);
  }
}

}  // namespace
}  // namespace mnk::makehuman
