#include "iic/frame_solve.h"

#include <Eigen/SparseCore>
#include <cmath>

#include "core/error.h"
#include "iic/geometry.h"

namespace mnk::iic {
namespace {

using Frames = std::vector<Eigen::Matrix3d>;
std::size_t at(int32_t i) { return static_cast<std::size_t>(i); }

// Soft targets of each free unknown, weighted and summed: sum_w w * target (world frames).
Frames weighted_soft_targets(const FaceSystem& sys, const FrameTargets& t, Eigen::Index n_faces) {
  const Pattern& p = sys.pattern();
  Frames out(at(static_cast<int32_t>(sys.unknowns())), Eigen::Matrix3d::Zero());
  if (p.uniform > 0) {
    if (!t.uniform || static_cast<Eigen::Index>(t.uniform->size()) != n_faces)
      throw InternalError("uniform frame targets missing");
    for (Eigen::Index f = 0; f < n_faces; ++f) {
      const int32_t i = sys.free_index()[at(static_cast<int32_t>(f))];
      if (i >= 0) out[at(i)] += p.uniform * (*t.uniform)[at(static_cast<int32_t>(f))];
    }
  }
  for (std::size_t s = 0; s < p.soft.size(); ++s)
    out[at(sys.free_index()[at(p.soft[s])])] += p.soft_weights[s] * t.soft[s];
  return out;
}

// Propagates G_L = G_R T (or G_R = G_L T^T) from the root along a spanning tree.
Frames propagate(const IicTopology& topo, const Frames& T, int32_t root, const Eigen::Matrix3d& G_root) {
  Frames G(at(static_cast<int32_t>(topo.topology().face_count())));
  G[at(root)] = G_root;
  const std::vector<TreeStep> other = root == 0 ? std::vector<TreeStep>{} : topo.spanning_tree(root);
  const std::vector<TreeStep>& tree = root == 0 ? topo.default_tree() : other;
  for (const TreeStep& s : tree) {
    const Eigen::Matrix3d& Te = T[at(s.dual)];
    G[at(s.face)] = s.face_is_L ? Eigen::Matrix3d(G[at(s.parent)] * Te)
                                : Eigen::Matrix3d(G[at(s.parent)] * Te.transpose());
  }
  return G;
}



// Vectors of the gauged CG: one 3x3 matrix Y_i per free face, stored as row i (row-major
// 3x3) of an n by 9 row-major matrix, so that the preconditioner solves all nine at once.
using Block = linalg::RowMatrixXd;
using Map3 = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
using CMap3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

inline CMap3 get(const Block& Y, Eigen::Index i) { return CMap3(Y.data() + 9 * i); }
inline Map3 ref(Block& Y, Eigen::Index i) { return Map3(Y.data() + 9 * i); }

// The gauged system sum ||Y_L - Y_R C_e||^2 + sum w ||Y_f - B_f||^2 over free faces and its
// fixed-Laplacian preconditioner.
struct GaugedSystem {
  struct Link {
    int32_t r, l;  // free indices
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> C;
  };
  std::vector<Link> links;  // dual edges with both faces free
  Eigen::VectorXd diag;     // degree + soft weight
  const FaceSystem* sys = nullptr;

  // out = A Y; returns <Y, A Y> (accumulated on the way, saving a pass over the vectors).
  double apply(const Block& Y, Block& out) const {
    out = Y.array().colwise() * diag.array();
    double yay = Y.cwiseProduct(out).sum();
    for (const Link& k : links) {
      const Eigen::Matrix3d YrC = get(Y, k.r) * k.C;
      ref(out, k.l) -= YrC;
      ref(out, k.r).noalias() -= get(Y, k.l) * k.C.transpose();
      yay -= 2.0 * get(Y, k.l).cwiseProduct(YrC).sum();
    }
    return yay;
  }
  // Vectors are kept in the factor's row order, so the solve needs no permuting copies.
  void precondition(const Block& R, Block& Z) const { sys->row_solver().solve_permuted(R, Z); }
};

}  // namespace

Frames solve_frames_gauged(const IicTopology& topo, const FaceSystem& sys, const Frames& T,
                           const FrameTargets& targets, const FrameSolveSettings& settings,
                           FrameScratch& sc, FrameSolveStats* stats) {
  const Pattern& p = sys.pattern();
  const std::vector<int32_t>& fi = sys.free_index();
  const std::vector<DualEdge>& dual = topo.dual();
  const Eigen::Index nf = topo.topology().face_count();
  const Eigen::Index n = sys.unknowns();
  FrameSolveStats st;

  // 1. Initial gauge by propagation from a constrained face (or face 0 with the identity).
  int32_t root = 0;
  Eigen::Matrix3d G_root = Eigen::Matrix3d::Identity();
  if (!p.hard.empty()) {
    root = p.hard[0];
    G_root = targets.hard[0];
  } else if (!p.soft.empty()) {
    root = p.soft[0];
    G_root = orthonormalize(targets.soft[0], Orthonormalization::SVD);
  }
  Frames G = targets.gauge ? *targets.gauge : propagate(topo, T, root, G_root);
  for (std::size_t h = 0; h < p.hard.size(); ++h) G[at(p.hard[h])] = targets.hard[h];

  // Soft targets (sum of w * H per free face) and their rotation part for the gauge steps.
  const Frames soft_sum = weighted_soft_targets(sys, targets, nf);
  const Eigen::VectorXd& w_soft = sys.soft_weight();

  // 2. Gauss-Newton on the rotations: min sum ||r_L - r_R - w_e||^2 (+ soft), G <- exp(r) G.
  linalg::RowMatrixXd rhs(n, 3);
  for (int step = 0; step < (targets.gauge ? 0 : settings.gauge_steps); ++step) {
    rhs.setZero();
    double worst = 0;
    for (std::size_t d = 0; d < dual.size(); ++d) {
      const DualEdge& de = dual[d];
      const Eigen::Vector3d w = rotation_log(G[at(de.R)] * T[d] * G[at(de.L)].transpose());
      worst = std::max(worst, w.norm());
      const int32_t r = fi[at(de.R)], l = fi[at(de.L)];
      if (l >= 0) rhs.row(l) += w.transpose();
      if (r >= 0) rhs.row(r) -= w.transpose();
    }
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int32_t i = fi[at(static_cast<int32_t>(f))];
      if (i < 0 || w_soft[i] == 0) continue;
      // The weighted mean target's rotation pulls G_f toward it.
      const Eigen::Matrix3d H = orthonormalize(soft_sum[at(i)] / w_soft[i], Orthonormalization::SVD);
      rhs.row(i) += w_soft[i] * rotation_log(H * G[at(static_cast<int32_t>(f))].transpose()).transpose();
    }
    if (worst < 1e-13) break;
    sys.solve_rows_in_place(rhs);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int32_t i = fi[at(static_cast<int32_t>(f))];
      if (i >= 0) G[at(static_cast<int32_t>(f))] = rotation_exp(rhs.row(i).transpose()) * G[at(static_cast<int32_t>(f))];
    }
    ++st.gauge_steps;
  }

  // 3. CG on the exact system in the gauge: unknowns Y_i (X_f = Y_f G_f), connection
  //    C_e = G_R T_e G_L^T; hard faces have Y = H G^T = I.
  // Unknown i lives at row pos[i] of the CG vectors (the preconditioner factor's order).
  const std::vector<int>& perm = sys.row_solver().permutation();
  std::vector<int32_t> pos(perm.size());
  for (std::size_t j = 0; j < perm.size(); ++j) pos[at(perm[j])] = static_cast<int32_t>(j);
  auto slot = [&](int32_t i) { return i < 0 ? -1 : pos[at(i)]; };
  GaugedSystem gs;
  gs.sys = &sys;
  gs.diag.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) gs.diag[pos[at(static_cast<int32_t>(i))]] = sys.degree()[i] + w_soft[i];
  gs.links.reserve(dual.size());
  Block& b = sc.b;
  b.setZero(n, 9);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    if (i >= 0 && w_soft[i] != 0) ref(b, slot(i)) += soft_sum[at(i)] * G[at(static_cast<int32_t>(f))].transpose();
  }
  for (int32_t d : sys.free_links()) {
    const int32_t r = slot(fi[at(dual[at(d)].R)]), l = slot(fi[at(dual[at(d)].L)]);
    gs.links.push_back({r, l, G[at(dual[at(d)].R)] * T[at(d)] * G[at(dual[at(d)].L)].transpose()});
  }
  for (std::size_t d = 0; d < dual.size(); ++d) {  // edges to hard faces feed the right-hand side
    const int32_t r = slot(fi[at(dual[d].R)]), l = slot(fi[at(dual[d].L)]);
    if ((r >= 0) == (l >= 0)) continue;
    const Eigen::Matrix3d C = G[at(dual[d].R)] * T[d] * G[at(dual[d].L)].transpose();
    if (r >= 0) ref(b, r) += C.transpose();
    else ref(b, l) += C;
  }

  Block &y = sc.y, &res = sc.res, &z = sc.z, &dir = sc.dir, &Ad = sc.Ad;
  y.setZero(n, 9);
  res.resize(n, 9);
  z.resize(n, 9);
  dir.resize(n, 9);
  Ad.resize(n, 9);
  for (Eigen::Index i = 0; i < n; ++i) ref(y, i).setIdentity();
  gs.apply(y, Ad);
  res = b - Ad;
  const double bnorm = b.norm();
  double rnorm = res.norm();
  const double goal = settings.tolerance * (bnorm > 0 ? bnorm : 1.0);
  if (rnorm > goal) {
    gs.precondition(res, z);
    dir = z;
    double rz = res.cwiseProduct(z).sum();
    const Eigen::Index len = n * 9;
    while (st.iterations < settings.max_iterations) {
      const double alpha = rz / gs.apply(dir, Ad);
      // One pass: y += alpha dir, res -= alpha Ad, |res|^2.
      double* py = y.data();
      double* pr = res.data();
      const double* pd = dir.data();
      const double* pa = Ad.data();
      double rr = 0;
      for (Eigen::Index q = 0; q < len; ++q) {
        py[q] += alpha * pd[q];
        pr[q] -= alpha * pa[q];
        rr += pr[q] * pr[q];
      }
      ++st.iterations;
      rnorm = std::sqrt(rr);
      if (rnorm <= goal) break;
      gs.precondition(res, z);
      const double rz_new = res.cwiseProduct(z).sum();
      const double beta = rz_new / rz;
      rz = rz_new;
      dir = z + beta * dir;
    }
  }
  st.relative_residual = rnorm / (bnorm > 0 ? bnorm : 1.0);
  st.converged = rnorm <= goal;
  if (stats) *stats = st;

  Frames X(at(static_cast<int32_t>(nf)));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    X[at(static_cast<int32_t>(f))] = i >= 0 ? Eigen::Matrix3d(get(y, slot(i)) * G[at(static_cast<int32_t>(f))])
                                            : G[at(static_cast<int32_t>(f))];
  }
  return X;
}

Frames DirectFrameSolver::solve(const IicTopology& topo, const FaceSystem& sys, const Frames& T,
                                const FrameTargets& targets) {
  // Unknowns U_f = X_f^T (3 rows per free face, 3 right-hand sides): sum ||U_L - T^T U_R||^2.
  const Pattern& p = sys.pattern();
  const std::vector<int32_t>& fi = sys.free_index();
  const std::vector<DualEdge>& dual = topo.dual();
  const Eigen::Index nf = topo.topology().face_count();
  const Eigen::Index n = sys.unknowns();
  std::vector<Eigen::Matrix3d> hard_of(at(static_cast<int32_t>(nf)));
  for (std::size_t h = 0; h < p.hard.size(); ++h) hard_of[at(p.hard[h])] = targets.hard[h];
  const Frames soft_sum = weighted_soft_targets(sys, targets, nf);

  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(dual.size() * 9 + static_cast<std::size_t>(3 * n));
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(3 * n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double d = sys.degree()[i] + sys.soft_weight()[i];
    for (int k = 0; k < 3; ++k) trip.emplace_back(3 * i + k, 3 * i + k, d);
    rhs.middleRows(3 * i, 3) = soft_sum[at(static_cast<int32_t>(i))].transpose();
  }
  for (std::size_t d = 0; d < dual.size(); ++d) {
    const int32_t r = fi[at(dual[d].R)], l = fi[at(dual[d].L)];
    const Eigen::Matrix3d& Te = T[d];
    if (r >= 0 && l >= 0) {
      // Block (L, R) = -T^T, block (R, L) = -T; keep the upper triangle.
      const bool l_first = l < r;
      const int32_t a = l_first ? l : r, c = l_first ? r : l;
      const Eigen::Matrix3d B = l_first ? Eigen::Matrix3d(-Te.transpose()) : Eigen::Matrix3d(-Te);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) trip.emplace_back(3 * a + i, 3 * c + j, B(i, j));
    } else if (r >= 0) {
      rhs.middleRows(3 * r, 3) += Te * hard_of[at(dual[d].L)].transpose();
    } else if (l >= 0) {
      rhs.middleRows(3 * l, 3) += Te.transpose() * hard_of[at(dual[d].R)].transpose();
    }
  }
  linalg::SparseMatrix A(3 * n, 3 * n);
  A.setFromTriplets(trip.begin(), trip.end());
  A.makeCompressed();
  if (!has_analysis_ || !(analysed_ == p)) {
    factor_.analyze(A);
    analysed_ = p;
    has_analysis_ = true;
  }
  factor_.factorize(A);
  factor_.solve_in_place(rhs);
  Frames X(at(static_cast<int32_t>(nf)));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    X[at(static_cast<int32_t>(f))] =
        i >= 0 ? Eigen::Matrix3d(rhs.middleRows(3 * i, 3).transpose()) : hard_of[at(static_cast<int32_t>(f))];
  }
  return X;
}

}  // namespace mnk::iic
