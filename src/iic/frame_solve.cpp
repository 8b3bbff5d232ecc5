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

double dot(const Frames& a, const Frames& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i].cwiseProduct(b[i]).sum();
  return s;
}

}  // namespace

Frames solve_frames_gauged(const IicTopology& topo, const FaceSystem& sys, const Frames& T,
                           const FrameTargets& targets, const FrameSolveSettings& settings,
                           linalg::SolveWorkspace& ws, FrameSolveStats* stats) {
  const Pattern& p = sys.pattern();
  const std::vector<int32_t>& fi = sys.free_index();
  const std::vector<DualEdge>& dual = topo.dual();
  const Eigen::Index nf = topo.topology().face_count();
  const auto n = static_cast<std::size_t>(sys.unknowns());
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
  Frames G = propagate(topo, T, root, G_root);
  for (std::size_t h = 0; h < p.hard.size(); ++h) G[at(p.hard[h])] = targets.hard[h];

  // Soft targets (sum of w * H per free face) and their rotation part for the gauge steps.
  const Frames soft_sum = weighted_soft_targets(sys, targets, nf);
  const Eigen::VectorXd& w_soft = sys.soft_weight();

  // 2. Gauss-Newton on the rotations: min sum ||r_L - r_R - w_e||^2 (+ soft), G <- exp(r) G.
  Eigen::MatrixXd rhs(static_cast<Eigen::Index>(n), 3);
  for (int step = 0; step < settings.gauge_steps; ++step) {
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
    sys.solve_in_place(rhs, ws);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int32_t i = fi[at(static_cast<int32_t>(f))];
      if (i >= 0) G[at(static_cast<int32_t>(f))] = rotation_exp(rhs.row(i).transpose()) * G[at(static_cast<int32_t>(f))];
    }
    ++st.gauge_steps;
  }

  // 3. CG on the exact system in the gauge: unknowns Y_i (X_f = Y_f G_f), connection
  //    C_e = G_R T_e G_L^T, energy sum ||Y_L - Y_R C_e||^2 + soft.
  Frames C(dual.size());
  for (std::size_t d = 0; d < dual.size(); ++d)
    C[d] = G[at(dual[d].R)] * T[d] * G[at(dual[d].L)].transpose();
  const Eigen::VectorXd& deg = sys.degree();
  Frames b(n, Eigen::Matrix3d::Zero());
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    if (i >= 0 && w_soft[i] != 0) b[at(i)] = soft_sum[at(i)] * G[at(static_cast<int32_t>(f))].transpose();
  }
  // Hard faces: Y_h = H_h G_h^T = I (their gauge is their target).
  for (std::size_t d = 0; d < dual.size(); ++d) {
    const int32_t r = fi[at(dual[d].R)], l = fi[at(dual[d].L)];
    if (r >= 0 && l < 0) b[at(r)] += C[d].transpose();
    if (l >= 0 && r < 0) b[at(l)] += C[d];
  }
  auto apply = [&](const Frames& y, Frames& out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = (deg[static_cast<Eigen::Index>(i)] + w_soft[static_cast<Eigen::Index>(i)]) * y[i];
    for (std::size_t d = 0; d < dual.size(); ++d) {
      const int32_t r = fi[at(dual[d].R)], l = fi[at(dual[d].L)];
      if (r < 0 || l < 0) continue;
      out[at(l)].noalias() -= y[at(r)] * C[d];
      out[at(r)].noalias() -= y[at(l)] * C[d].transpose();
    }
  };
  Eigen::MatrixXd buf(static_cast<Eigen::Index>(n), 9);
  auto precondition = [&](const Frames& r, Frames& z) {
    for (std::size_t i = 0; i < n; ++i)
      buf.row(static_cast<Eigen::Index>(i)) = Eigen::Map<const Eigen::Matrix<double, 1, 9>>(r[i].data());
    sys.solve_in_place(buf, ws);
    for (std::size_t i = 0; i < n; ++i)
      Eigen::Map<Eigen::Matrix<double, 1, 9>>(z[i].data()) = buf.row(static_cast<Eigen::Index>(i));
  };
  Frames y(n, Eigen::Matrix3d::Identity()), res(n), z(n), dir(n), Ad(n);
  apply(y, Ad);
  for (std::size_t i = 0; i < n; ++i) res[i] = b[i] - Ad[i];
  const double bnorm = std::sqrt(dot(b, b));
  double rnorm = std::sqrt(dot(res, res));
  const double goal = settings.tolerance * (bnorm > 0 ? bnorm : 1.0);
  if (rnorm > goal) {
    precondition(res, z);
    dir = z;
    double rz = dot(res, z);
    while (st.iterations < settings.max_iterations) {
      apply(dir, Ad);
      const double alpha = rz / dot(dir, Ad);
      for (std::size_t i = 0; i < n; ++i) {
        y[i] += alpha * dir[i];
        res[i] -= alpha * Ad[i];
      }
      ++st.iterations;
      rnorm = std::sqrt(dot(res, res));
      if (rnorm <= goal) break;
      precondition(res, z);
      const double rz_new = dot(res, z);
      const double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t i = 0; i < n; ++i) dir[i] = z[i] + beta * dir[i];
    }
  }
  st.relative_residual = rnorm / (bnorm > 0 ? bnorm : 1.0);
  st.converged = rnorm <= goal;
  if (stats) *stats = st;

  Frames X(at(static_cast<int32_t>(nf)));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    X[at(static_cast<int32_t>(f))] = i >= 0 ? Eigen::Matrix3d(y[at(i)] * G[at(static_cast<int32_t>(f))])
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
