#include "scan/shape_prior.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scan/point_tree.h"
#include "scan/random_bodies.h"

namespace mnk::scan {

MatrixX3d ShapeSpace::body(const Eigen::VectorXd& z) const {
  const Eigen::VectorXd flat = basis * sd.cwiseProduct(z);
  MatrixX3d V = mean;
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int c = 0; c < 3; ++c) V(i, c) += flat[3 * i + c];
  return V;
}

MatrixX3d prior_body(const ShapeSpace& space, const Eigen::VectorXd& z, double sigma) {
  Eigen::RowVector3d c = space.mean.colwise().mean();
  c[1] = space.mean.col(1).minCoeff();
  return space.body(z) + sigma * (space.mean.rowwise() - c);
}

ShapeSpace shape_space_of(const std::vector<MatrixX3d>& bodies, int components) {
  const auto n = static_cast<Eigen::Index>(bodies.size());
  if (components < 1 || components > n - 1)
    throw InvalidInputError("a shape space of " + std::to_string(components) + " components needs more than " +
                            std::to_string(components) + " bodies, got " + std::to_string(n));
  const Eigen::Index nv = bodies[0].rows();
  Eigen::MatrixXd X(n, 3 * nv);
  for (Eigen::Index s = 0; s < n; ++s) {
    if (bodies[static_cast<std::size_t>(s)].rows() != nv) throw InvalidInputError("shape space bodies differ in size");
    X.row(s) = Eigen::Map<const Eigen::RowVectorXd>(bodies[static_cast<std::size_t>(s)].data(), 3 * nv);
  }
  const Eigen::RowVectorXd mean = X.colwise().mean();
  X.rowwise() -= mean;
  // Components from the small Gram matrix (n << 3 #V).
  const Eigen::MatrixXd G = X * X.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(G);
  ShapeSpace sp;
  sp.mean = Eigen::Map<const MatrixX3d>(mean.data(), nv, 3);
  sp.basis.resize(3 * nv, components);
  sp.sd.resize(components);
  for (int j = 0; j < components; ++j) {
    const Eigen::Index e = n - 1 - j;
    const double lambda = std::max(es.eigenvalues()[e], 1e-12);
    sp.basis.col(j) = X.transpose() * es.eigenvectors().col(e) / std::sqrt(lambda);
    sp.sd[j] = std::sqrt(lambda / static_cast<double>(n - 1));
  }
  return sp;
}

ShapeSpace makehuman_shape_space(const makehuman::BodyModel& model, double scale, double y_shift, int samples,
                                 int components, uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<MatrixX3d> bodies;
  bodies.reserve(static_cast<std::size_t>(samples));
  for (int s = 0; s < samples; ++s) {
    MatrixX3d V = scale * model.compose(random_body_params(model, rng));
    V.col(1).array() += y_shift;
    bodies.push_back(std::move(V));
  }
  return shape_space_of(bodies, components);
}

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& p) {
  Eigen::Matrix3d S;
  S << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return S;
}

}  // namespace

Eigen::VectorXd fit_shape_prior(const ShapeSpace& space, const MatrixX3i& F, const ScanCloud& cloud,
                                const std::vector<LandmarkPair>& landmarks, Rigid& to_body,
                                const PriorFitOptions& options, double* scale) {
  // Unknowns: z (k, regularized), a scale sigma about the mean body's floor centre (free, so
  // that a tall or short scan is reached without leaning on the prior), and a small rigid
  // correction of the scan (omega, tau):
  //   V(z, sigma) = mean + sigma (mean - c) + BS z.
  const auto k = static_cast<Eigen::Index>(space.size());
  const Eigen::Index n = k + 7;
  const PointTree scan_tree(cloud.P);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(k);
  double sigma = scale ? *scale : 0.0;
  const Eigen::MatrixXd BS = space.basis * space.sd.asDiagonal();  // 3 #V by k
  const Eigen::Index nv = space.mean.rows();
  Eigen::RowVector3d c = space.mean.colwise().mean();
  c[1] = space.mean.col(1).minCoeff();
  const MatrixX3d centred = space.mean.rowwise() - c;
  // Scan points for the scan -> body direction: about 6000.
  const Eigen::Index step = std::max<Eigen::Index>(1, cloud.P.rows() / 6000);
  const double back_weight = static_cast<double>(nv) / static_cast<double>((cloud.P.rows() + step - 1) / step);
  for (int it = 0; it < options.iterations; ++it) {
    MatrixX3d V = space.body(z) + sigma * centred;
    const MatrixX3d VN = vertex_normals(V, F);
    const Rigid to_scan = to_body.inverse();
    const double limit = std::max(20.0, options.max_distance_mm * std::pow(0.75, it));
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd row(n);
    // One point-to-plane pair (vertex i, scan point p with normal nn, body frame), weight w.
    const auto add_pair = [&](Eigen::Index i, const Eigen::Vector3d& p, const Eigen::Vector3d& nn, double w) {
      row.head(k) = (nn.transpose() * BS.middleRows(3 * i, 3)).transpose();
      row[k] = nn.dot(centred.row(i));
      row.segment<3>(k + 1) = -p.cross(nn);
      row.tail<3>() = -nn;
      // Residual with the parts linear in the unknowns taken out: r0 = n.(mean - p).
      const double r0 = nn.dot(space.mean.row(i).transpose() - p);
      H.selfadjointView<Eigen::Lower>().rankUpdate(row, w);
      g -= w * row * r0;
    };
    for (Eigen::Index i = 0; i < nv; ++i) {
      const Eigen::Vector3d x = V.row(i).transpose();
      double d2 = 0;
      const int j = scan_tree.nearest(to_scan.apply(x), &d2);
      if (d2 > limit * limit || cloud.boundary[static_cast<std::size_t>(j)]) continue;
      const Eigen::Vector3d p = to_body.apply(Eigen::Vector3d(cloud.P.row(j).transpose()));
      const Eigen::Vector3d nn = to_body.R * cloud.N.row(j).transpose();
      if (std::abs(nn.dot(VN.row(i))) < options.min_normal_cos) continue;
      add_pair(i, p, nn, 1.0);
    }
    // Scan -> body: every scan point pulls its nearest vertex, so that the head, hands and
    // feet of the scan are reached even where the body does not reach them yet.
    const PointTree body_tree(V);
    for (Eigen::Index j = 0; j < cloud.P.rows(); j += step) {
      const Eigen::Vector3d p = to_body.apply(Eigen::Vector3d(cloud.P.row(j).transpose()));
      double d2 = 0;
      const int i = body_tree.nearest(p, &d2);
      if (d2 > limit * limit) continue;
      const Eigen::Vector3d nn = to_body.R * cloud.N.row(j).transpose();
      if (std::abs(nn.dot(VN.row(i))) < options.min_normal_cos) continue;
      add_pair(i, p, nn, back_weight);
    }
    for (const LandmarkPair& lm : landmarks) {
      Eigen::MatrixXd Jz = Eigen::MatrixXd::Zero(3, k);
      Eigen::Vector3d m0 = Eigen::Vector3d::Zero(), mc = Eigen::Vector3d::Zero();
      for (const auto& [v, w] : lm.weights) {
        Jz += w * BS.middleRows(3 * v, 3);
        m0 += w * space.mean.row(v).transpose();
        mc += w * centred.row(v).transpose();
      }
      const Eigen::Vector3d p = to_body.apply(lm.target);
      Eigen::MatrixXd J(3, n);
      J << Jz, mc, skew(p), -Eigen::Matrix3d::Identity();
      const double w = options.landmark_weight;
      H.selfadjointView<Eigen::Lower>().rankUpdate(J.transpose(), w);
      g -= w * J.transpose() * (m0 - p);
    }
    H.diagonal().head(k).array() += options.prior_weight;
    H.diagonal().tail(7).array() += 1e-6 * std::max(1.0, H.diagonal().tail(7).maxCoeff());
    const Eigen::VectorXd s = H.selfadjointView<Eigen::Lower>().ldlt().solve(g);
    if (!s.allFinite()) throw SolverError("the shape prior fit is singular");
    z = s.head(k);
    sigma = s[k];
    const Eigen::Vector3d w = s.segment<3>(k + 1);
    Rigid step_motion;
    if (w.norm() > 0) step_motion.R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    step_motion.t = s.tail<3>();
    to_body = to_body.then(step_motion);
  }
  if (scale) *scale = sigma;
  return z;
}

}  // namespace mnk::scan
