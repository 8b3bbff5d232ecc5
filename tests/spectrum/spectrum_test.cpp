#include "spectrum/spectrum.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>

#include "core/error.h"
#include "spectrum/spectrum_fixtures.h"
#include "support/test_data.h"

namespace mnk::spectrum {
namespace {

double relative_difference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / a.norm(); }

Spectrum spectrum_of(const TriMesh& m, Kind kind, int k) {
  SpectrumOptions o;
  o.kind = kind;
  o.k = k;
  return compute_spectrum(m, o);
}

TEST(Spectrum, UnitSphereLaplaceBeltramiIsLTimesLPlusOne) {
  // Spherical harmonics of degree l: eigenvalue l (l + 1), multiplicity 2 l + 1.
  const TriMesh sphere = test::icosphere(5);  // 10,242 vertices (at 2,562, l = 5 is off by 1.1%)
  const Spectrum s = spectrum_of(sphere, Kind::LaplaceBeltrami, 34);  // lambda_1 .. lambda_36
  EXPECT_LT(std::abs(s.eigenvalues[0]), 1e-9);
  double worst = 0;
  for (int l = 1; l <= 5; ++l)
    for (int i = l * l; i < (l + 1) * (l + 1); ++i) {
      const double exact = l * (l + 1.0), err = std::abs(s.eigenvalues[i] - exact) / exact;
      EXPECT_LT(err, 0.01) << "l = " << l << ", lambda_" << i + 1 << " = " << s.eigenvalues[i];
      worst = std::max(worst, err);
    }
  std::printf("[ report ] unit icosphere (10242 vertices), LB vs l(l+1), l <= 5: worst relative error %.3g%%\n",
              100 * worst);
}

TEST(Spectrum, RigidMotionLeavesTheDescriptorsUnchanged) {
  const TriMesh body = test::makehuman_base_body();
  TriMesh moved = body;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  moved.V = (body.V * R.transpose()).rowwise() + Eigen::RowVector3d(3.0, -12.5, 40.0);
  for (Kind kind : {Kind::MDS, Kind::LaplaceBeltrami}) {
    const double d = relative_difference(spectrum_of(body, kind, 50).descriptor, spectrum_of(moved, kind, 50).descriptor);
    EXPECT_LE(d, 1e-10) << kind_name(kind);
    std::printf("[ report ] rigid motion, MakeHuman body, k = 50, %s: relative change %.3g\n", kind_name(kind), d);
  }
}

TEST(Spectrum, IsometricBendOfATube) {
  // The tube's wall bent isometrically (cross-section circle -> pinched oval of equal length,
  // rings at equal arc length): only edge lengths across the bend change, at second order.
  const TriMesh straight = test::tube(48, 60, 1.0, 8.0, 0.0);
  const TriMesh bent = test::tube(48, 60, 1.0, 8.0, 0.35);
  double mds = 0, lb = 0;
  for (Kind kind : {Kind::MDS, Kind::LaplaceBeltrami}) {
    const double d = relative_difference(spectrum_of(straight, kind, 100).descriptor, spectrum_of(bent, kind, 100).descriptor);
    (kind == Kind::MDS ? mds : lb) = d;
    std::printf("[ report ] isometric bend of a tube (2928 vertices), k = 100, %s: relative change %.3g%%\n",
                kind_name(kind), 100 * d);
  }
  EXPECT_LE(mds, 0.005);
  EXPECT_LE(lb, 0.05);  // reported beside MDS; bound only against gross errors
}

TEST(Spectrum, ParameterizationIndependenceReport) {
  struct Pair {
    const char* name;
    TriMesh a, b;
  };
  const Pair pairs[] = {
      {"icosphere(4) vs UV sphere 35x72", test::icosphere(4), test::uv_sphere(35, 72)},
      {"torus 96x32 vs staggered torus 96x32", test::torus(96, 32, 2.0, 0.75), test::torus(96, 32, 2.0, 0.75, true)},
  };
  for (const Pair& p : pairs) {
    const double mds = relative_difference(spectrum_of(p.a, Kind::MDS, 50).descriptor, spectrum_of(p.b, Kind::MDS, 50).descriptor);
    const double lb = relative_difference(spectrum_of(p.a, Kind::LaplaceBeltrami, 50).descriptor,
                                          spectrum_of(p.b, Kind::LaplaceBeltrami, 50).descriptor);
    std::printf("[ report ] two meshings, %s, k = 50: MDS %.3g%%, LB %.3g%%\n", p.name, 100 * mds, 100 * lb);
    // The cotangent Laplacian converges to the surface's operator; both meshings are fine.
    EXPECT_LT(lb, 0.02) << p.name;
  }
}

TEST(Spectrum, KIsCappedByTheVertexCount) {
  const TriMesh small = test::icosphere(1);  // 42 vertices: at most k = 39
  SpectrumOptions o;
  o.k = 39;
  EXPECT_EQ(compute_spectrum(small, o).descriptor.size(), 39);
  o.k = 40;
  try {
    compute_spectrum(small, o);
    FAIL() << "expected RangeError";
  } catch (const RangeError& e) {
    EXPECT_NE(std::string(e.what()).find("42 vertices"), std::string::npos) << e.what();
  }
  o.k = 0;
  EXPECT_THROW(compute_spectrum(small, o), RangeError);
}

TEST(Spectrum, DescriptorIsNormalizedByLambda2AndScaleFree) {
  const TriMesh m = test::torus(24, 12, 2.0, 0.6);
  const Spectrum s = spectrum_of(m, Kind::MDS, 20);
  ASSERT_EQ(s.eigenvalues.size(), 22);
  EXPECT_LT(std::abs(s.eigenvalues[0]), 1e-10 * s.eigenvalues[1]);
  for (int i = 0; i < 20; ++i) EXPECT_DOUBLE_EQ(s.descriptor[i], s.eigenvalues[i + 2] / s.eigenvalues[1]);
  TriMesh big = m;
  big.V *= 3.0;
  EXPECT_LT(relative_difference(s.descriptor, spectrum_of(big, Kind::MDS, 20).descriptor), 1e-10);
  EXPECT_LT(relative_difference(spectrum_of(m, Kind::LaplaceBeltrami, 20).descriptor,
                                spectrum_of(big, Kind::LaplaceBeltrami, 20).descriptor), 1e-10);
}

TEST(Spectrum, EigenvectorsOnRequest) {
  const TriMesh m = test::torus(24, 12, 2.0, 0.6);
  SpectrumOptions o;
  o.k = 20;
  o.want_vectors = true;
  const Spectrum s = compute_spectrum(m, o);
  ASSERT_EQ(s.eigenvectors.rows(), m.V.rows());
  ASSERT_EQ(s.eigenvectors.cols(), 22);
  // The first is constant (M-normalized: 1 / sqrt(sum of degrees)).
  const double c = 1.0 / std::sqrt(6.0 * m.V.rows());
  EXPECT_LT((s.eigenvectors.col(0).cwiseAbs().array() - c).abs().maxCoeff(), 1e-8);
}

TEST(Spectrum, BatchMatchesSingleSolvesWithAndWithoutWarmStart) {
  const TriMesh a = test::makehuman_base_body();
  const TriMesh b = test::makehuman_body_with({{"torso/torso-scale-horiz-incr.target", 0.8}});
  SpectrumOptions o;
  o.k = 40;
  const Spectrum ra = compute_spectrum(a, o), rb = compute_spectrum(b, o);
  for (bool warm : {false, true}) {
    SpectrumBatch batch(a.F, a.V.rows(), o, warm);
    const Spectrum ba = batch.compute(a.V), bb = batch.compute(b.V);
    EXPECT_LT(relative_difference(ra.descriptor, ba.descriptor), 1e-10) << warm;
    EXPECT_LT(relative_difference(rb.descriptor, bb.descriptor), 1e-10) << warm;
  }
  EXPECT_GT(relative_difference(ra.descriptor, rb.descriptor), 1e-4);  // the bodies differ
  SpectrumBatch batch(a.F, a.V.rows(), o);
  EXPECT_THROW(batch.compute(a.V.topRows(100)), TopologyError);
  o.k = 20000;
  EXPECT_THROW(SpectrumBatch(a.F, a.V.rows(), o), RangeError);
}

}  // namespace
}  // namespace mnk::spectrum
