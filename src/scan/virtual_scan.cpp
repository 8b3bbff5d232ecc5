#include "scan/virtual_scan.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/splitmix64.h"
#include "measure/landmarks.h"

namespace mnk::scan {

namespace {

double uniform(SplitMix64& r) { return r.centered_unit() + 0.5; }

double gaussian(SplitMix64& r) {
  const double u = std::max(uniform(r), 1e-300), v = uniform(r);
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}

// Whether a body-frame point lies where scanners leave holes.
struct HoleRegions {
  double floor = 0, top = 0;
  std::vector<std::pair<Eigen::Vector3d, double>> balls;
  bool contains(const Eigen::Vector3d& p) const {
    if (p.y() < floor + 12.0 || p.y() > top - 25.0) return true;
    for (const auto& [c, r] : balls)
      if ((p - c).squaredNorm() < r * r) return true;
    return false;
  }
};

HoleRegions hole_regions(const MatrixX3d& V, const body::Template& t) {
  HoleRegions h;
  h.floor = V.col(1).minCoeff();
  h.top = V.col(1).maxCoeff();
  const auto ball = [&](const char* id, double r) {
    const int i = t.landmarks.find(id);
    if (i >= 0) h.balls.emplace_back(measure::landmark_position(t.landmarks[static_cast<std::size_t>(i)], V), r);
  };
  ball("crotch", 45.0);
  ball("axilla_l", 40.0);
  ball("axilla_r", 40.0);
  return h;
}

}  // namespace

VirtualScan make_virtual_scan(const MatrixX3d& truth_V, const body::Template& t, const VirtualScanOptions& o) {
  SplitMix64 rng(o.seed);
  const HoleRegions holes = hole_regions(truth_V, t);
  MatrixX3d P;
  MatrixX3i F;
  if (o.proxy) {
    MatrixX3d B = truth_V;
    B.col(1).array() -= t.y_shift;
    B /= t.scale;
    P = makehuman::deform_proxy(*o.proxy, B) * t.scale;
    P.col(1).array() += t.y_shift;
    F = o.proxy->mesh.F;
  } else {
    const MatrixX3i& TF = t.mesh.F;
    std::vector<double> cum(static_cast<std::size_t>(TF.rows()));
    double total = 0;
    for (Eigen::Index f = 0; f < TF.rows(); ++f) {
      const Eigen::Vector3d a = truth_V.row(TF(f, 0)), b = truth_V.row(TF(f, 1)), c = truth_V.row(TF(f, 2));
      total += 0.5 * (b - a).cross(c - a).norm();
      cum[static_cast<std::size_t>(f)] = total;
    }
    P.resize(o.points, 3);
    for (int s = 0; s < o.points; ++s) {
      const double u = uniform(rng) * total;
      const auto f = static_cast<Eigen::Index>(std::lower_bound(cum.begin(), cum.end(), u) - cum.begin());
      double r1 = std::sqrt(uniform(rng)), r2 = uniform(rng);
      const Eigen::Vector3d a = truth_V.row(TF(f, 0)), b = truth_V.row(TF(f, 1)), c = truth_V.row(TF(f, 2));
      P.row(s) = ((1 - r1) * a + r1 * (1 - r2) * b + r1 * r2 * c).transpose();
    }
  }
  if (o.holes) {
    std::vector<int32_t> keep_index(static_cast<std::size_t>(P.rows()), -1);
    int32_t kept = 0;
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      if (!holes.contains(P.row(i).transpose())) keep_index[static_cast<std::size_t>(i)] = kept++;
    MatrixX3d Q(kept, 3);
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      if (keep_index[static_cast<std::size_t>(i)] >= 0) Q.row(keep_index[static_cast<std::size_t>(i)]) = P.row(i);
    std::vector<Eigen::Index> faces;
    for (Eigen::Index f = 0; f < F.rows(); ++f)
      if (keep_index[static_cast<std::size_t>(F(f, 0))] >= 0 && keep_index[static_cast<std::size_t>(F(f, 1))] >= 0 &&
          keep_index[static_cast<std::size_t>(F(f, 2))] >= 0)
        faces.push_back(f);
    MatrixX3i G(static_cast<Eigen::Index>(faces.size()), 3);
    for (std::size_t a = 0; a < faces.size(); ++a)
      for (int k = 0; k < 3; ++k) G(static_cast<Eigen::Index>(a), k) = keep_index[static_cast<std::size_t>(F(faces[a], k))];
    P = Q;
    F = G;
  }
  if (o.noise_sd_mm > 0)
    for (Eigen::Index i = 0; i < P.rows(); ++i)
      for (int k = 0; k < 3; ++k) P(i, k) += o.noise_sd_mm * gaussian(rng);
  VirtualScan v;
  if (o.moved) {
    const double heading = 2.0 * M_PI * uniform(rng);
    const double tilt = o.max_tilt_deg * M_PI / 180.0 * uniform(rng);
    const double az = 2.0 * M_PI * uniform(rng);
    const Eigen::Vector3d tilt_axis(std::cos(az), 0, std::sin(az));
    v.motion.R = (Eigen::AngleAxisd(tilt, tilt_axis) * Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitY())).toRotationMatrix();
    v.motion.t = Eigen::Vector3d(1000.0 * uniform(rng) - 500.0, 1000.0 * uniform(rng) - 500.0, 1000.0 * uniform(rng) - 500.0);
  }
  v.truth = v.motion.apply(truth_V);
  v.scan.V = v.motion.apply(P) * (o.metres ? 0.001 : 1.0);
  v.scan.F = F;
  return v;
}

}  // namespace mnk::scan
