#include "measure/gradient.h"

#include <algorithm>
#include <numeric>

namespace mnk::measure {

void VertexGradient::scale(double s) {
  for (auto& d : d_) d *= s;
}

void VertexGradient::append(const VertexGradient& other, double s) {
  vertex_.insert(vertex_.end(), other.vertex_.begin(), other.vertex_.end());
  for (const auto& d : other.d_) d_.push_back(s * d);
}

void VertexGradient::compress() {
  if (vertex_.empty()) return;
  const int32_t top = *std::max_element(vertex_.begin(), vertex_.end());
  if (vertex_.size() > 4096 && static_cast<std::size_t>(top) < 4 * vertex_.size()) {
    // Dense terms (a volume's: three per face): accumulate by vertex instead of sorting.
    std::vector<Eigen::Vector3d> acc(static_cast<std::size_t>(top) + 1, Eigen::Vector3d::Zero());
    std::vector<char> used(acc.size(), 0);
    for (std::size_t i = 0; i < vertex_.size(); ++i) acc[vertex_[i]] += d_[i], used[vertex_[i]] = 1;
    vertex_.clear();
    d_.clear();
    for (std::size_t v = 0; v < acc.size(); ++v)
      if (used[v]) vertex_.push_back(static_cast<int32_t>(v)), d_.push_back(acc[v]);
    return;
  }
  std::vector<std::size_t> order(vertex_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return vertex_[a] < vertex_[b]; });
  std::vector<int32_t> v;
  std::vector<Eigen::Vector3d> d;
  for (std::size_t i : order) {
    if (!v.empty() && v.back() == vertex_[i]) {
      d.back() += d_[i];
    } else {
      v.push_back(vertex_[i]);
      d.push_back(d_[i]);
    }
  }
  vertex_ = std::move(v);
  d_ = std::move(d);
}

MatrixX3d VertexGradient::dense(Eigen::Index n_vertices) const {
  MatrixX3d G = MatrixX3d::Zero(n_vertices, 3);
  for (std::size_t i = 0; i < vertex_.size(); ++i) G.row(vertex_[i]) += d_[i].transpose();
  return G;
}

void VertexGradient::pull_back(const std::vector<Eigen::Matrix<double, 3, 4>>& M) {
  for (std::size_t i = 0; i < vertex_.size(); ++i)
    d_[i] = M[static_cast<std::size_t>(vertex_[i])].leftCols<3>().transpose() * d_[i];
}

void crossing_gradient(const MatrixX3d& V, const Eigen::Vector3d& n, double c, int32_t a, int32_t b,
                       const Eigen::Vector3d& g, VertexGradient& out, Eigen::Vector3d& gn, double& gc) {
  // As edge_crossing: parametrized from the lower index. x = xa + t (xb - xa), t = da / D,
  // D = da - db; dt/dda = -db / D^2, dt/ddb = da / D^2, dda = n.dxa + xa.dn - dc.
  if (a > b) std::swap(a, b);
  const Eigen::Vector3d xa = V.row(a).transpose(), xb = V.row(b).transpose();
  const double da = n.dot(xa) - c, db = n.dot(xb) - c, D = da - db;
  const double t = da / D;
  const double s = g.dot(xb - xa);  // d(value)/dt
  const double ta = -db / (D * D), tb = da / (D * D);
  out.add(a, (1 - t) * g + s * ta * n);
  out.add(b, t * g + s * tb * n);
  gn += s * (ta * xa + tb * xb);
  gc += -s * (ta + tb);
}

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

std::vector<int> convex_hull_indices(const std::vector<Eigen::Vector2d>& p) {
  // Andrew's monotone chain on indices, with the tie and collinearity rules of
  // convex_hull_perimeter (hull.cpp), so that both see the same hull.
  std::vector<int> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0);
  auto less = [&](int a, int b) { return p[a].x() != p[b].x() ? p[a].x() < p[b].x() : p[a].y() < p[b].y(); };
  std::sort(idx.begin(), idx.end(), less);
  idx.erase(std::unique(idx.begin(), idx.end(), [&](int a, int b) { return p[a] == p[b]; }), idx.end());
  const std::size_t n = idx.size();
  if (n < 2) return idx;
  std::vector<int> h(2 * n);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (k >= 2 && cross(p[h[k - 2]], p[h[k - 1]], p[idx[i]]) <= 0) --k;
    h[k++] = idx[i];
  }
  for (std::size_t i = n - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(p[h[k - 2]], p[h[k - 1]], p[idx[i]]) <= 0) --k;
    h[k++] = idx[i];
  }
  h.resize(k - 1);  // h[k-1] repeats h[0]
  return h;
}

std::vector<Eigen::Vector2d> hull_perimeter_gradient(const std::vector<Eigen::Vector2d>& p) {
  std::vector<Eigen::Vector2d> g(p.size(), Eigen::Vector2d::Zero());
  const std::vector<int> h = convex_hull_indices(p);
  const std::size_t k = h.size();
  if (k < 2) return g;
  for (std::size_t i = 0; i < k; ++i) {
    const int cur = h[i], nxt = h[(i + 1) % k];
    const Eigen::Vector2d e = p[nxt] - p[cur];
    const double len = e.norm();
    if (!(len > 0)) continue;
    g[nxt] += e / len;
    g[cur] -= e / len;
  }
  return g;
}

}  // namespace mnk::measure
