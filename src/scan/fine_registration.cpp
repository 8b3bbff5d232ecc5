#include "scan/fine_registration.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "core/error.h"
#include "linalg/sparse_cholesky.h"
#include "scan/point_tree.h"

namespace mnk::scan {

namespace {

std::vector<std::pair<int32_t, int32_t>> unique_edges(const MatrixX3i& F) {
  std::vector<std::pair<int32_t, int32_t>> e;
  e.reserve(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int32_t a = F(f, k), b = F(f, (k + 1) % 3);
      if (a > b) std::swap(a, b);
      e.emplace_back(a, b);
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

}  // namespace

FineResult fine_register(const MatrixX3d& X, const MatrixX3i& F, const ScanCloud& cloud, const Rigid& to_body,
                         const std::vector<LandmarkPair>& landmarks, const FineOptions& options,
                         const std::function<bool(int, int)>& cancel) {
  const Eigen::Index nv = X.rows();
  // The scan in the body frame, once.
  const MatrixX3d P = to_body.apply(cloud.P);
  const MatrixX3d N = cloud.N * to_body.R.transpose();
  const PointTree tree(P);
  const auto edges = unique_edges(F);
  const double side_limit = std::max(options.side_spacings * cloud.spacing, options.min_side_mm);
  const double side2 = side_limit * side_limit;

  // Fixed part: a L (stiffness times the graph Laplacian) + b M^T M; the data weights go on the
  // diagonal. One pattern for every iteration, analysed once.
  std::vector<Eigen::Triplet<double>> base;
  for (const auto& [a, b] : edges) {
    base.emplace_back(a, a, 1.0);
    base.emplace_back(b, b, 1.0);
    base.emplace_back(std::min(a, b), std::max(a, b), -1.0);
  }
  linalg::SparseMatrix L(nv, nv), M(nv, nv), W(nv, nv);
  L.setFromTriplets(base.begin(), base.end());
  std::vector<Eigen::Triplet<double>> mt;
  for (const LandmarkPair& lm : landmarks)
    for (const auto& [u, wu] : lm.weights)
      for (const auto& [v, wv] : lm.weights)
        if (u <= v) mt.emplace_back(u, v, wu * wv);
  M.setFromTriplets(mt.begin(), mt.end());
  std::vector<Eigen::Triplet<double>> diag;
  for (Eigen::Index i = 0; i < nv; ++i) diag.emplace_back(i, i, 1.0);
  W.setFromTriplets(diag.begin(), diag.end());

  int total = 0;
  for (const FineStage& s : options.stages) total += s.iterations;
  int done = 0;

  MatrixX3d V = X;
  FineResult result;
  result.supported.assign(static_cast<std::size_t>(nv), 0);
  linalg::SparseCholesky chol;
  bool analysed = false;
  Eigen::VectorXd w(nv);
  Eigen::MatrixXd rhs(nv, 3);
  for (const FineStage& stage : options.stages) {
    const double limit2 = stage.max_distance * stage.max_distance;
    for (int it = 0; it < stage.iterations; ++it) {
      if (cancel && cancel(done, total)) throw CancelledError("scan fitting was cancelled");
      const MatrixX3d VN = vertex_normals(V, F);
      // Targets q_i: the vertex moved by P_i (p - x), the point-to-plane step plus mu of the rest.
      rhs.setZero();
      for (Eigen::Index i = 0; i < nv; ++i) {
        const Eigen::Vector3d x = V.row(i).transpose();
        double d2 = 0;
        const int j = tree.nearest(x, &d2);
        w[i] = 0;
        result.supported[static_cast<std::size_t>(i)] = 0;
        if (d2 > limit2 || cloud.boundary[static_cast<std::size_t>(j)]) continue;
        const Eigen::Vector3d n = N.row(j).transpose();
        if (n.dot(VN.row(i)) < options.min_normal_cos) continue;
        const Eigen::Vector3d r = P.row(j).transpose() - x;
        const double along = n.dot(r);
        const Eigen::Vector3d side = r - along * n;
        if (side.squaredNorm() > side2) continue;
        w[i] = 1;
        result.supported[static_cast<std::size_t>(i)] = 1;
        const Eigen::Vector3d q = x + along * n + options.tangent_share * side;
        // Unknown: the new position y = X + d; rows: w (y - q) + a L (y - X) + b M (y) = b m.
        rhs.row(i) = q.transpose();
      }
      // System in y: (W + a L + b M^T M) y = W q + a L X + b M^T targets.
      for (Eigen::Index i = 0; i < nv; ++i) W.coeffRef(i, i) = w[i] + 1e-8;
      linalg::SparseMatrix A = W + stage.stiffness * L + options.landmark_weight * M;
      Eigen::MatrixXd B = W * rhs;
      // a L X (L symmetric: use the full matrix from its upper triangle).
      const linalg::SparseMatrix Lfull = L.selfadjointView<Eigen::Upper>();
      B += stage.stiffness * (Lfull * X);
      for (const LandmarkPair& lm : landmarks) {
        const Eigen::Vector3d t = to_body.apply(lm.target);
        for (const auto& [v, wv] : lm.weights) B.row(v) += options.landmark_weight * wv * t.transpose();
      }
      if (!analysed) {
        chol.analyze(A);
        analysed = true;
      }
      chol.factorize(A);
      const Eigen::MatrixXd Y = chol.solve(B);
      if (!Y.allFinite()) throw SolverError("the fine registration solve gave non-finite positions");
      V = Y;
      ++done;
    }
  }
  result.V = V;
  return result;
}

}  // namespace mnk::scan
