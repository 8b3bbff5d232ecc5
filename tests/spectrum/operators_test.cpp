#include "spectrum/operators.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "spectrum/spectrum_fixtures.h"
#include "support/test_data.h"

namespace mnk::spectrum {
namespace {

Eigen::MatrixXd full(const linalg::SparseMatrix& upper) {
  return Eigen::MatrixXd(linalg::SparseMatrix(upper.selfadjointView<Eigen::Upper>()));
}

double surface_area(const TriMesh& m) {
  double a = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    a += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
  return a;
}

TEST(SpectrumOperators, MdsIsTheInverseLengthGraphLaplacianOverDegree) {
  const TriMesh m = test::torus(8, 6, 2.0, 0.7);
  const Topology topo(m.F, m.V.rows());
  const Pencil p = build_pencil(Kind::MDS, m.V, topo);
  const Eigen::MatrixXd K = full(p.K);
  EXPECT_LT(K.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);  // constants in the null space
  const auto& E = topo.edges();
  for (Eigen::Index e = 0; e < E.rows(); ++e)
    EXPECT_NEAR(K(E(e, 0), E(e, 1)), -1.0 / (m.V.row(E(e, 0)) - m.V.row(E(e, 1))).norm(), 1e-14);
  EXPECT_EQ((K.array() != 0).count(), m.V.rows() + 2 * E.rows());
  // A triangulated torus grid has degree 6 everywhere.
  EXPECT_EQ(p.mass, Eigen::VectorXd::Constant(m.V.rows(), 6.0));
}

TEST(SpectrumOperators, LaplaceBeltramiMixedAreasTileTheSurface) {
  // Meyer et al.'s mixed areas partition the surface exactly, obtuse triangles included.
  for (const TriMesh& m : {test::icosphere(2), test::uv_sphere(9, 14), test::tube(10, 4, 1.0, 3.0, 0.3)}) {
    const Topology topo(m.F, m.V.rows());
    const Pencil p = build_pencil(Kind::LaplaceBeltrami, m.V, topo);
    EXPECT_NEAR(p.mass.sum(), surface_area(m), 1e-12 * surface_area(m));
    EXPECT_GT(p.mass.minCoeff(), 0.0);
    const Eigen::MatrixXd K = full(p.K);
    EXPECT_LT(K.rowwise().sum().cwiseAbs().maxCoeff(), 1e-12);
  }
  // The cotangent form is the P1 stiffness matrix: x' K x approximates the integral of the
  // tangential gradient |grad_S x|^2 = 1 - x^2 over the unit sphere, 4 pi * 2/3.
  const TriMesh s = test::icosphere(4);
  const Pencil p = build_pencil(Kind::LaplaceBeltrami, s.V, Topology(s.F, s.V.rows()));
  const Eigen::VectorXd x = s.V.col(0);
  EXPECT_NEAR(x.dot(full(p.K) * x), 8 * M_PI / 3, 0.01 * 8 * M_PI / 3);
}

TEST(SpectrumOperators, CotangentWeightsOfARightIsoscelesPair) {
  // Two right triangles sharing their hypotenuse: both angles opposite it are 90 degrees, so
  // its weight is 0; each leg is opposite a 45-degree angle: weight cot(45)/2 = 1/2.
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  const Pencil p = build_pencil(Kind::LaplaceBeltrami, m.V, Topology(m.F, 4));
  const Eigen::MatrixXd K = full(p.K);
  EXPECT_NEAR(K(0, 2), 0.0, 1e-15);
  EXPECT_NEAR(K(0, 1), -0.5, 1e-15);
  EXPECT_NEAR(K(1, 2), -0.5, 1e-15);
  // Right triangles are not obtuse, so Voronoi areas apply: 1/4 at the right angle and 1/8 at
  // each 45-degree corner; every corner of the unit square collects 1/4.
  for (int v = 0; v < 4; ++v) EXPECT_NEAR(p.mass[v], 0.25, 1e-15);
}

TEST(SpectrumOperators, MeshesWithoutASpectrumAreTypedErrors) {
  TriMesh m = test::icosphere(1);
  const Topology topo(m.F, m.V.rows());
  TriMesh collapsed = m;
  collapsed.V.row(m.F(0, 1)) = collapsed.V.row(m.F(0, 0));
  EXPECT_THROW(build_pencil(Kind::MDS, collapsed.V, topo), MeshError);
  EXPECT_THROW(build_pencil(Kind::LaplaceBeltrami, collapsed.V, topo), MeshError);
  EXPECT_THROW(build_pencil(Kind::MDS, m.V.topRows(m.V.rows() - 1), topo), TopologyError);
  MatrixX3d nan = m.V;
  nan(3, 1) = NAN;
  EXPECT_THROW(build_pencil(Kind::MDS, nan, topo), InvalidInputError);

  // Two spheres: lambda_2 = 0, no normalization.
  TriMesh two = m;
  two.V.resize(2 * m.V.rows(), 3);
  two.V << m.V, m.V.rowwise() + Eigen::RowVector3d(5, 0, 0);
  two.F.resize(2 * m.F.rows(), 3);
  two.F << m.F, m.F.array() + static_cast<int32_t>(m.V.rows());
  EXPECT_THROW(build_pencil(Kind::MDS, two.V, Topology(two.F, two.V.rows())), MeshError);
  // A vertex no face uses.
  MatrixX3d extra(m.V.rows() + 1, 3);
  extra << m.V, Eigen::RowVector3d(9, 9, 9);
  EXPECT_THROW(build_pencil(Kind::MDS, extra, Topology(m.F, extra.rows())), MeshError);
}

}  // namespace
}  // namespace mnk::spectrum
