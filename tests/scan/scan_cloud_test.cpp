#include <gtest/gtest.h>

#include "core/error.h"
#include "io/mesh_io.h"
#include "scan/scan_cloud.h"

namespace mnk::scan {
namespace {

// A 1.7-unit-tall box of points, in the given unit.
MatrixX3d column(double height, int n = 400) {
  MatrixX3d P(n, 3);
  for (int i = 0; i < n; ++i) P.row(i) << 0.1 * height * std::cos(i), height * i / (n - 1.0), 0.1 * height * std::sin(i);
  return P;
}

TEST(Units, MetresAndMillimetresFromTheHeight) {
  EXPECT_EQ(detect_units(column(1.7)), Units::Metres);
  EXPECT_EQ(detect_units(column(1700)), Units::Millimetres);
  EXPECT_EQ(detect_units(column(0.9)), Units::Metres);  // a child
}

TEST(Units, CentimetresAndOtherScalesAreRefused) {
  EXPECT_THROW(detect_units(column(170)), RangeError);    // cm
  EXPECT_THROW(detect_units(column(66.9)), RangeError);   // inches
  EXPECT_THROW(detect_units(column(17000)), RangeError);  // 0.1 mm
}

TEST(ScanCloud, PointsOnlyPlyGetsNormalsAndMillimetres) {
  std::string ply = "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  // A cylinder of radius 0.15 m, 1.7 m tall: normals are radial.
  for (int i = 0; i < 400; ++i) {
    const double a = 2 * M_PI * (i % 20) / 20.0;
    ply += std::to_string(0.15 * std::cos(a)) + " " + std::to_string(1.7 * (i / 20) / 19.0) + " " +
           std::to_string(0.15 * std::sin(a)) + "\n";
  }
  const TriMesh m = io::parse_mesh(ply, io::Format::Ply, "cyl.ply");
  ASSERT_EQ(m.F.rows(), 0);
  const ScanCloud c = make_scan_cloud(m);
  EXPECT_EQ(c.units, Units::Metres);
  EXPECT_NEAR(c.P.col(1).maxCoeff(), 1700.0, 1e-3);
  EXPECT_FALSE(c.had_faces);
  for (Eigen::Index i = 0; i < c.P.rows(); ++i) {
    const Eigen::Vector3d radial(c.P(i, 0), 0, c.P(i, 2));
    EXPECT_GT(std::abs(c.N.row(i).dot(radial.normalized())), 0.95) << i;
  }
  EXPECT_GT(c.spacing, 0);
}

TEST(ScanCloud, RefusesTooFewOrNonFinitePoints) {
  TriMesh m;
  m.V = column(1.7, 50);
  EXPECT_THROW(make_scan_cloud(m), InvalidInputError);
  m.V = column(1.7, 200);
  m.V(7, 1) = std::nan("");
  EXPECT_THROW(make_scan_cloud(m), InvalidInputError);
}

}  // namespace
}  // namespace mnk::scan
