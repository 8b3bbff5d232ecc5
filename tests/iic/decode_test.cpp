// Decoding blends: the gauged solver reproduces the direct least-squares solve of eq. 4.5,
// refinement lowers the length error, decoders sharing a topology run in parallel, bad input.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "core/cpu_clock.h"
#include "core/error.h"
#include "iic/blend.h"
#include "iic/decode.h"
#include "iic/geometry.h"
#include "iic_test_util.h"
#include "support/makehuman_bodies.h"
#include "support/test_data.h"

namespace mnk::test {
namespace {

struct BodyBlend {
  std::shared_ptr<const iic::IicTopology> topo;
  iic::Coordinates x;
  BodyBlend() {
    const TriMesh& base = makehuman_base_body();
    topo = std::make_shared<const iic::IicTopology>(base.F, base.V.rows());
    std::vector<iic::Coordinates> c;
    for (const MatrixX3d& V : makehuman_bodies(10)) c.push_back(iic::encode(topo->topology(), V));
    std::vector<const iic::Coordinates*> p;
    for (const auto& y : c) p.push_back(&y);
    x = iic::blend(p, {0.22, 0.16, 0.13, 0.11, 0.10, 0.09, 0.07, 0.06, 0.04, 0.02});
  }
};
const BodyBlend& body_blend() {
  static const BodyBlend b;
  return b;
}

TEST(IicDecode, GaugedSolverMatchesDirectLeastSquaresOnABlend) {
  const BodyBlend& b = body_blend();
  iic::Decoder dec(b.topo);
  iic::DecodeOptions direct;
  direct.solver = iic::FrameSolver::Direct;
  iic::DecodeReport rd, rg;
  const MatrixX3d Vd = dec.decode(b.x, direct, {}, &rd);
  const MatrixX3d Vg = dec.decode(b.x, {}, {}, &rg);
  EXPECT_TRUE(rd.used_direct);
  EXPECT_FALSE(rg.used_direct);
  EXPECT_TRUE(rg.frames.converged);
  EXPECT_LE(rg.frames.iterations, 20);
  EXPECT_LE((Vg - Vd).rowwise().norm().maxCoeff(), 1e-6 * bbox_diagonal(Vd));
  // A blend of different bodies is not exactly consistent: the LS solution misses some lengths.
  EXPECT_GT(rg.length_error, 1e-5);
  EXPECT_LT(rg.length_error, 0.02);
}

TEST(IicDecode, OrthonormalizationsAgreeAndRefinementLowersTheLengthError) {
  const BodyBlend& b = body_blend();
  iic::Decoder dec(b.topo);
  iic::DecodeReport r0;
  const MatrixX3d V0 = dec.decode(b.x, {}, {}, &r0);
  for (auto o : {iic::Orthonormalization::GramSchmidt, iic::Orthonormalization::SVD}) {
    iic::DecodeOptions opt;
    opt.orthonormalization = o;
    // On consistent input the methods agree exactly (round_trip_test). On this blend of 10
    // different bodies the LS frames far from the anchor face are visibly not orthonormal, and
    // the methods differ by a few per cent of the size (measured 1.4% to 2.9%).
    const double d = (dec.decode(b.x, opt) - V0).rowwise().norm().maxCoeff() / bbox_diagonal(V0);
    std::printf("orthonormalization %d vs QR: max vertex difference %.3g of the bbox diagonal\n",
                static_cast<int>(o), d);
    EXPECT_LE(d, 0.05);
  }
  iic::DecodeOptions refine;
  refine.refine_max_iterations = 10;
  refine.refine_epsilon = 1e-4;
  iic::DecodeReport r1;
  dec.decode(b.x, refine, {}, &r1);
  EXPECT_GE(r1.refine_iterations, 1);
  EXPECT_LE(r1.refine_iterations, 10);
  EXPECT_LT(r1.length_error, r0.length_error);
}

// The SVD orthonormalization takes a Newton polar iteration where det X > 0: it must return
// the SVD's U V^T to rounding, near rotations (what decodes produce) and far from them, and
// keep the SVD's det fix-up and rank test where the SVD decides.
// The stage times account for the decode: each stage of a warm decode with refinement took
// time, the CG's preconditioner solves are a part of the CG, and the stages add up to at most the
// thread's CPU time for the whole call.
TEST(IicDecode, StageTimesAccountForTheDecode) {
  const BodyBlend& b = body_blend();
  iic::Decoder dec(b.topo);
  iic::DecodeOptions opt;
  opt.refine_max_iterations = 2;
  opt.refine_epsilon = 1e-9;
  iic::DecodeReport rep;
  dec.decode(b.x, opt, {}, &rep);
  const double start = thread_cpu_seconds();
  dec.decode(b.x, opt, {}, &rep);
  const double call = thread_cpu_seconds() - start;
  const iic::DecodeSeconds& c = rep.cpu;
  const iic::FrameSolveSeconds& f = rep.frames.cpu;
  ASSERT_GT(rep.frames.iterations, 0);
  ASSERT_GT(rep.refine_iterations, 0);
  for (double stage : {c.rotations, c.frames, c.orthonormalization, c.vertices, c.refinement, f.propagation,
                       f.gauge, f.connections, f.cg, f.preconditioner, f.output})
    EXPECT_GT(stage, 0.0);
  EXPECT_LE(f.preconditioner, f.cg);
  EXPECT_LE(f.propagation + f.gauge + f.connections + f.cg + f.output, c.frames + 1e-6);
  EXPECT_LE(c.rotations + c.frames + c.orthonormalization + c.vertices + c.length_error + c.refinement, call + 1e-6);
}

TEST(IicDecode, SvdOrthonormalizationIsTheSvdsNearestRotation) {
  auto svd_rotation = [](const Eigen::Matrix3d& X) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(X, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d U = svd.matrixU();
    if ((U * svd.matrixV().transpose()).determinant() < 0) U.col(2) = -U.col(2);
    return Eigen::Matrix3d(U * svd.matrixV().transpose());
  };
  std::srand(20);
  double worst = 0;
  int tried = 0;
  for (double spread : {1e-6, 1e-3, 0.05, 0.3, 1.0, 3.0}) {
    for (int k = 0; k < 200; ++k) {
      const Eigen::Matrix3d R = iic::rotation_exp(Eigen::Vector3d::Random() * 3.0);
      const double s = 0.5 + std::abs(Eigen::Vector3d::Random().x());
      const Eigen::Matrix3d X = s * R + spread * Eigen::Matrix3d::Random();
      if (X.determinant() <= 0) continue;
      const Eigen::Matrix3d Q = iic::orthonormalize(X, iic::Orthonormalization::SVD);
      worst = std::max(worst, (Q - svd_rotation(X)).cwiseAbs().maxCoeff());
      ++tried;
    }
  }
  EXPECT_GT(tried, 1000);
  EXPECT_LT(worst, 1e-13);
  // A reflection: the SVD's fix-up flips the column of the smallest singular value.
  const Eigen::Matrix3d M = Eigen::Vector3d(1.0, 0.9, -0.2).asDiagonal();
  const Eigen::Matrix3d Qm = iic::orthonormalize(M, iic::Orthonormalization::SVD);
  EXPECT_LT((Qm - svd_rotation(M)).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_NEAR(Qm.determinant(), 1.0, 1e-14);
  // Rank deficient: refused, as before.
  const Eigen::Matrix3d S = Eigen::Vector3d(1.0, 1.0, 1e-14).asDiagonal();
  EXPECT_THROW(iic::orthonormalize(S, iic::Orthonormalization::SVD), SolverError);
}

TEST(IicDecode, DecodersSharingATopologyRunInParallel) {
  const BodyBlend& b = body_blend();
  MatrixX3d out[2];
  std::thread t[2];
  for (int k = 0; k < 2; ++k)
    t[k] = std::thread([&, k] {
      iic::Decoder dec(b.topo);
      out[k] = dec.decode(b.x);
    });
  for (auto& th : t) th.join();
  EXPECT_EQ((out[0] - out[1]).cwiseAbs().maxCoeff(), 0.0);
}

TEST(IicDecode, BadInput) {
  const TriMesh s = icosphere(1);
  auto topo = std::make_shared<const iic::IicTopology>(s.F, s.V.rows());
  const iic::Coordinates x = iic::encode(topo->topology(), s.V);
  iic::Decoder dec(topo);
  EXPECT_THROW(dec.decode(x.topRows(x.rows() - 1)), InvalidInputError);
  iic::Coordinates bad = x;
  bad(2, 1) = std::nan("");
  EXPECT_THROW(dec.decode(bad), InvalidInputError);
  bad = x;
  bad(4, 0) = -1.0;
  EXPECT_THROW(dec.decode(bad), InvalidInputError);
  iic::Handles h;
  h.positions.push_back({static_cast<int32_t>(s.V.rows()), Eigen::Vector3d::Zero(), true, 1.0});
  EXPECT_THROW(dec.decode(x, {}, h), InvalidInputError);
  h.positions = {{0, Eigen::Vector3d::Zero(), false, -2.0}};
  EXPECT_THROW(dec.decode(x, {}, h), InvalidInputError);
  h.positions.clear();
  h.frames.push_back({0, 2.0 * Eigen::Matrix3d::Identity(), true, 1.0});
  EXPECT_THROW(dec.decode(x, {}, h), InvalidInputError);
  h.frames = {{0, Eigen::Matrix3d::Identity(), true, 1.0}, {0, Eigen::Matrix3d::Identity(), false, 1.0}};
  EXPECT_THROW(dec.decode(x, {}, h), InvalidInputError);

  // Meshes IIC cannot handle: non-manifold edge, two separate parts.
  MatrixX3i F3(3, 3);
  F3 << 0, 1, 2, 1, 0, 3, 0, 1, 4;
  EXPECT_THROW(iic::IicTopology(F3, 5), MeshError);
  MatrixX3i F2(2, 3);
  F2 << 0, 1, 2, 3, 4, 5;
  EXPECT_THROW(iic::IicTopology(F2, 6), TopologyError);
  EXPECT_THROW(iic::IicTopology(s.F, s.V.rows() + 1), TopologyError);  // a vertex in no face
}

}  // namespace
}  // namespace mnk::test
