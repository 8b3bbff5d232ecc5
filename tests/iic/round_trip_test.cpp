// decode(encode(M)) = M up to a rigid motion, on closed, genus-1 and open meshes and the
// MakeHuman body, with every orthonormalization and both frame solvers.
#include <gtest/gtest.h>

#include "iic/decode.h"
#include "iic/encode.h"
#include "iic_test_util.h"
#include "support/makehuman_bodies.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

using iic::Decoder;
using iic::DecodeOptions;

void expect_round_trip(const TriMesh& m, const DecodeOptions& opt, const char* name) {
  auto topo = std::make_shared<const iic::IicTopology>(m.F, m.V.rows());
  const iic::Coordinates x = iic::encode(topo->topology(), m.V);
  Decoder dec(topo);
  iic::DecodeReport rep;
  const MatrixX3d V = dec.decode(x, opt, {}, &rep);
  const double tol = 1e-6 * bbox_diagonal(m.V);
  EXPECT_LE(rigid_distance(V, m.V), tol) << name;
  // Anchored at the original's face 0 frame and vertex 0, the result is the mesh itself.
  const MatrixX3d W = dec.decode(x, opt, iic::anchors_from(m.V, m.F));
  EXPECT_LE((W - m.V).rowwise().norm().maxCoeff(), tol) << name;
  EXPECT_LE(rep.length_error, 1e-9) << name;
  EXPECT_EQ(rep.flat_triangles, 0) << name;
}

TEST(IicRoundTrip, SphereTorusOpenGridAllMethods) {
  TriMesh grid_mesh = grid(12);
  // Lift the grid into a saddle so the open mesh has real angles.
  for (Eigen::Index v = 0; v < grid_mesh.V.rows(); ++v)
    grid_mesh.V(v, 2) = 0.4 * (grid_mesh.V(v, 0) - 0.5) * (grid_mesh.V(v, 1) - 0.5);
  const std::pair<const char*, TriMesh> meshes[] = {
      {"sphere", icosphere(3)}, {"torus", torus(32, 16, 1.0, 0.35)}, {"open", grid_mesh}};
  for (const auto& [name, m] : meshes) {
    for (auto o : {iic::Orthonormalization::QR, iic::Orthonormalization::GramSchmidt,
                   iic::Orthonormalization::SVD})
      for (auto s : {iic::FrameSolver::Gauged, iic::FrameSolver::Direct}) {
        DecodeOptions opt;
        opt.orthonormalization = o;
        opt.solver = s;
        expect_round_trip(m, opt, name);
      }
  }
}

TEST(IicRoundTrip, MakehumanBody) {
  const TriMesh& body = makehuman_base_body();
  expect_round_trip(body, DecodeOptions{}, "makehuman body");
  TriMesh other = body;
  other.V = makehuman_bodies(1)[0];
  expect_round_trip(other, DecodeOptions{}, "composed makehuman body");
}

}  // namespace
}  // namespace mnk::test
