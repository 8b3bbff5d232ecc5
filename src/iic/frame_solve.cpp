#include "iic/frame_solve.h"

#include <Eigen/SparseCore>
#include <cmath>

#include "core/cpu_clock.h"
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

// Propagates G_L = G_R T (or G_R = G_L T^T) from the root along a spanning tree into G, and
// marks the tree's dual edges in `on_tree`: their residual rotation G_R T G_L^T is exactly I.
void propagate(const IicTopology& topo, const Frames& T, int32_t root, const Eigen::Matrix3d& G_root, Frames& G,
               std::vector<char>& on_tree) {
  G.resize(at(static_cast<int32_t>(topo.topology().face_count())));
  on_tree.assign(topo.dual().size(), 0);
  G[at(root)] = G_root;
  const std::vector<TreeStep> other = root == 0 ? std::vector<TreeStep>{} : topo.spanning_tree(root);
  const std::vector<TreeStep>& tree = root == 0 ? topo.default_tree() : other;
  for (const TreeStep& s : tree) {
    const Eigen::Matrix3d& Te = T[at(s.dual)];
    G[at(s.face)] = s.face_is_L ? Eigen::Matrix3d(G[at(s.parent)] * Te)
                                : Eigen::Matrix3d(G[at(s.parent)] * Te.transpose());
    on_tree[at(s.dual)] = 1;
  }
}

// Vectors of the gauged CG: one 3x3 matrix Y_j per free face, stored as row j (row-major 3x3)
// of an n by 9 row-major matrix in the factor's row order, so that the preconditioner solves
// all nine columns at once without permuting copies.
using Block = linalg::RowMatrixXd;
using Map3 = Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;
using CMap3 = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>;

inline CMap3 get(const Block& Y, Eigen::Index i) { return CMap3(Y.data() + 9 * i); }
inline Map3 ref(Block& Y, Eigen::Index i) { return Map3(Y.data() + 9 * i); }

// acc -= Y (I + D) for row-major 3x3 arrays (Y double, D float), written out so that it inlines.
inline void subtract_product(double* acc, const double* Y, const float* D) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      acc[3 * r + c] -= Y[3 * r + c] + Y[3 * r] * static_cast<double>(D[c]) +
                        Y[3 * r + 1] * static_cast<double>(D[3 + c]) + Y[3 * r + 2] * static_cast<double>(D[6 + c]);
}
constexpr int32_t kPrefetchLinks = 12;

// The gauged system sum ||Y_L - Y_R C_k||^2 + sum w ||Y_f - B_f||^2 over free faces, applied
// row by row (each row gathers its at most three neighbours: no scattered writes).
struct GaugedSystem {
  const FaceSystem* sys = nullptr;
  // Per slot (systems.h): the block C_k or C_k^T as D = C - I, row-major. In the gauge C is
  // close to I, so D is small and single precision stores it with an absolute error far below
  // the CG's tolerance, at half the memory traffic of the operator's dominant stream.
  const float* blocks = nullptr;
  Eigen::VectorXd diag;  // degree + soft weight, by row

  // out = A Y; returns <Y, A Y> (accumulated on the way, saving a pass over the vectors).
  double apply(const Block& Y, Block& out) const {
    const std::vector<int32_t>& start = sys->row_link_start();
    const std::vector<int32_t>& neighbour = sys->row_neighbour();
    const double* y = Y.data();
    double* o = out.data();
    double yay = 0;
    const int32_t slots = start.back();
    for (Eigen::Index j = 0; j < diag.size(); ++j) {
      // The neighbours' rows are gathered from all over Y (the factor's order is not the
      // mesh's), so the loop waits on memory: fetch the rows a few links ahead.
      const int32_t ahead = start[at(static_cast<int32_t>(j))] + kPrefetchLinks;
      if (ahead < slots) {
        const double* p = y + 9 * static_cast<Eigen::Index>(neighbour[at(ahead)]);
        __builtin_prefetch(p);
        __builtin_prefetch(p + 8);
      }
      const double* yj = y + 9 * j;
      double acc[9];
      for (int c = 0; c < 9; ++c) acc[c] = diag[j] * yj[c];
      for (int32_t q = start[at(static_cast<int32_t>(j))]; q < start[at(static_cast<int32_t>(j)) + 1]; ++q)
        subtract_product(acc, y + 9 * static_cast<Eigen::Index>(neighbour[at(q)]), blocks + 9 * static_cast<Eigen::Index>(q));
      for (int c = 0; c < 9; ++c) {
        o[9 * j + c] = acc[c];
        yay += yj[c] * acc[c];
      }
    }
    return yay;
  }
  // A applied to Y = I (every row the identity): row j is diag_j I minus its blocks, no products.
  const Block& apply_to_identity(Block& out) const {
    const std::vector<int32_t>& start = sys->row_link_start();
    out.setZero(diag.size(), 9);
    for (Eigen::Index j = 0; j < diag.size(); ++j) {
      double* o = out.data() + 9 * j;
      o[0] = o[4] = o[8] = diag[j];
      for (int32_t q = start[at(static_cast<int32_t>(j))]; q < start[at(static_cast<int32_t>(j)) + 1]; ++q)
        for (int c = 0; c < 9; ++c) o[c] -= (c % 4 == 0 ? 1.0 : 0.0) + static_cast<double>(blocks[9 * static_cast<Eigen::Index>(q) + c]);
    }
    return out;
  }
  // z = P^-1 r, with r already in `single` (written there by the caller's pass over r); returns
  // <r, z>. Single precision is plenty for a preconditioner (float's 6e-8 is far below the CG's
  // default tolerance of 1e-5) and halves the memory traffic of the dominant sweeps.
  double precondition(linalg::SingleRows& single) const {
    return sys->row_solver().solve_permuted_single_in_place(single);
  }
};

}  // namespace

void solve_frames_gauged(const IicTopology& topo, const FaceSystem& sys, const Frames& T,
                         const FrameTargets& targets, const FrameSolveSettings& settings, FrameScratch& sc,
                         Frames& X, FrameSolveStats* stats) {
  const Pattern& p = sys.pattern();
  const std::vector<int32_t>& fi = sys.free_index();
  const std::vector<int32_t>& row = sys.factor_row();
  const std::vector<DualEdge>& dual = topo.dual();
  const Eigen::Index nf = topo.topology().face_count();
  const Eigen::Index n = sys.unknowns();
  const std::vector<int32_t>& element_row = sys.element_row();
  auto slot = [&](int32_t face) { return element_row[at(face)]; };
  FrameSolveStats st;
  CpuLap lap;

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
  Frames& G = sc.gauge;
  if (targets.gauge) G = *targets.gauge;
  else propagate(topo, T, root, G_root, G, sc.on_tree);
  for (std::size_t h = 0; h < p.hard.size(); ++h) G[at(p.hard[h])] = targets.hard[h];
  // Until the first gauge step moves G, tree edges have no residual (unless a second hard face
  // overwrote a propagated frame), so that step visits only the other third of the edges.
  bool skip_tree = !targets.gauge && p.hard.size() <= 1;
  lap(st.cpu.propagation);

  // Soft targets (sum of w * H per free face) and their rotation part for the gauge steps.
  const bool has_soft = p.uniform > 0 || !p.soft.empty();
  const Frames soft_sum = has_soft ? weighted_soft_targets(sys, targets, nf) : Frames{};
  const Eigen::VectorXd& w_soft = sys.soft_weight();

  // 2. Gauss-Newton on the rotations: min sum ||r_L - r_R - w_e||^2 (+ soft), G <- exp(r) G.
  Block& rhs = sc.steps;
  Block& rhs_solved = sc.steps_solved;
  for (int step = 0; step < (targets.gauge ? 0 : settings.gauge_steps); ++step) {
    rhs.setZero(n, 3);
    double worst = 0;
    for (std::size_t d = 0; d < dual.size(); ++d) {
      if (skip_tree && sc.on_tree[d]) continue;
      const DualEdge& de = dual[d];
      const Eigen::Vector3d w = rotation_log(G[at(de.R)] * T[d] * G[at(de.L)].transpose());
      worst = std::max(worst, w.norm());
      const int32_t r = slot(de.R), l = slot(de.L);
      if (l >= 0) rhs.row(l) += w.transpose();
      if (r >= 0) rhs.row(r) -= w.transpose();
    }
    for (Eigen::Index f = 0; has_soft && f < nf; ++f) {
      const int32_t i = fi[at(static_cast<int32_t>(f))];
      if (i < 0 || w_soft[i] == 0) continue;
      // The weighted mean target's rotation pulls G_f toward it.
      const Eigen::Matrix3d H = orthonormalize(soft_sum[at(i)] / w_soft[i], Orthonormalization::SVD);
      rhs.row(row[at(i)]) += w_soft[i] * rotation_log(H * G[at(static_cast<int32_t>(f))].transpose()).transpose();
    }
    skip_tree = false;
    if (worst < 1e-13) break;
    // The gauge only has to be near the solution: a single-precision solve is plenty.
    sys.row_solver().solve_permuted_single(rhs, rhs_solved, sc.single);
    for (Eigen::Index f = 0; f < nf; ++f) {
      const int32_t j = slot(static_cast<int32_t>(f));
      if (j >= 0) G[at(static_cast<int32_t>(f))] = rotation_exp(rhs_solved.row(j).transpose()) * G[at(static_cast<int32_t>(f))];
    }
    ++st.gauge_steps;
  }
  lap(st.cpu.gauge);

  // 3. CG on the exact system in the gauge: unknowns Y (X_f = Y_f G_f), connections
  //    C_k = G_R T_k G_L^T; hard faces have Y = H G^T = I.
  //    Walked in dual-edge order: T and G are then read nearly in sequence (in the factor's
  //    order both would be gathered at random), and only the block writes scatter.
  const std::vector<int32_t>& link_of_dual = sys.link_of_dual();
  const std::vector<int32_t>& link_slots = sys.link_slots();
  sc.blocks.resize(9 * link_slots.size());
  for (std::size_t d = 0; d < dual.size(); ++d) {
    const int32_t k = link_of_dual[d];
    if (k < 0) continue;
    const DualEdge& de = dual[d];
    const Eigen::Matrix3d C = G[at(de.R)] * T[d] * G[at(de.L)].transpose();
    const Eigen::Matrix3d D = C - Eigen::Matrix3d::Identity();
    using Map3f = Eigen::Map<Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>;
    Map3f(sc.blocks.data() + 9 * static_cast<std::size_t>(link_slots[2 * at(k)])) = D.cast<float>();
    Map3f(sc.blocks.data() + 9 * static_cast<std::size_t>(link_slots[2 * at(k) + 1])) = D.transpose().cast<float>();
  }
  GaugedSystem gs;
  gs.sys = &sys;
  gs.blocks = sc.blocks.data();
  gs.diag.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) gs.diag[row[at(static_cast<int32_t>(i))]] = sys.degree()[i] + w_soft[i];
  Block& b = sc.b;
  b.setZero(n, 9);
  for (Eigen::Index f = 0; has_soft && f < nf; ++f) {
    const int32_t i = fi[at(static_cast<int32_t>(f))];
    if (i >= 0 && w_soft[i] != 0) ref(b, row[at(i)]) += soft_sum[at(i)] * G[at(static_cast<int32_t>(f))].transpose();
  }
  for (std::size_t d = 0; d < dual.size(); ++d) {  // edges to hard faces feed the right-hand side
    const int32_t r = slot(dual[d].R), l = slot(dual[d].L);
    if ((r >= 0) == (l >= 0)) continue;
    const Eigen::Matrix3d C = G[at(dual[d].R)] * T[d] * G[at(dual[d].L)].transpose();
    if (r >= 0) ref(b, r) += C.transpose();
    else ref(b, l) += C;
  }

  lap(st.cpu.connections);

  // Preconditioned CG, with its vector updates fused into as few passes as possible: the
  // residual's update also writes its single-precision copy for the preconditioner, which
  // solves it in place, and z stays in single precision.
  Block &y = sc.y, &res = sc.res, &dir = sc.dir, &Ad = sc.Ad;
  linalg::SingleRows& z = sc.single;
  y.resize(n, 9);
  for (Eigen::Index i = 0; i < n; ++i) ref(y, i).setIdentity();
  dir.resize(n, 9);
  Ad.resize(n, 9);
  z.resize(n, 9);
  const Eigen::Index zs = z.stride();
  res = b - gs.apply_to_identity(Ad);
  const double bnorm = b.norm();
  double rnorm = res.norm();
  const double goal = settings.tolerance * (bnorm > 0 ? bnorm : 1.0);
  // y += alpha dir (deferred from the step that computed alpha, so that it shares this pass over
  // dir), then dir = z + beta dir.
  auto precondition = [&] {
    const double start = thread_cpu_seconds();
    const double rz = gs.precondition(z);
    st.cpu.preconditioner += thread_cpu_seconds() - start;
    return rz;
  };
  auto step_and_update_direction = [&](double alpha, double beta) {
    for (Eigen::Index i = 0; i < n; ++i) {
      double* yi = y.data() + 9 * i;
      double* d = dir.data() + 9 * i;
      const float* zi = z.values.data() + zs * i;
      for (int c = 0; c < 9; ++c) {
        yi[c] += alpha * d[c];
        d[c] = static_cast<double>(zi[c]) + beta * d[c];
      }
    }
  };
  if (rnorm > goal) {
    for (Eigen::Index i = 0; i < n; ++i)
      for (int c = 0; c < 9; ++c) z.values[static_cast<std::size_t>(zs * i + c)] = static_cast<float>(res(i, c));
    double rz = precondition();
    dir.setZero();
    step_and_update_direction(0.0, 0.0);
    while (st.iterations < settings.max_iterations) {
      const double dad = gs.apply(dir, Ad);
      const double alpha = rz / dad;
      // One pass: res -= alpha Ad, |res|^2, and res into z for the solve.
      double rr = 0;
      for (Eigen::Index i = 0; i < n; ++i) {
        double* pr = res.data() + 9 * i;
        const double* pa = Ad.data() + 9 * i;
        float* zi = z.values.data() + zs * i;
        for (int c = 0; c < 9; ++c) {
          pr[c] -= alpha * pa[c];
          rr += pr[c] * pr[c];
          zi[c] = static_cast<float>(pr[c]);
        }
      }
      ++st.iterations;
      rnorm = std::sqrt(rr);
      if (rnorm <= goal || st.iterations == settings.max_iterations) {
        y += alpha * dir;
        break;
      }
      const double rz_new = precondition();
      const double beta = rz_new / rz;
      rz = rz_new;
      step_and_update_direction(alpha, beta);
    }
  }
  st.relative_residual = rnorm / (bnorm > 0 ? bnorm : 1.0);
  st.converged = rnorm <= goal;
  lap(st.cpu.cg);

  X.resize(at(static_cast<int32_t>(nf)));
  for (Eigen::Index f = 0; f < nf; ++f) {
    const int32_t j = slot(static_cast<int32_t>(f));
    X[at(static_cast<int32_t>(f))] =
        j >= 0 ? Eigen::Matrix3d(get(y, j) * G[at(static_cast<int32_t>(f))]) : G[at(static_cast<int32_t>(f))];
  }
  lap(st.cpu.output);
  if (stats) *stats = st;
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
