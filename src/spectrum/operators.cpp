#include "spectrum/operators.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.h"

namespace mnk::spectrum {

namespace {

// The upper-triangle CSC pattern of a topology's pencils, with the value index of every
// diagonal and edge entry so that assembly writes values without searching.
struct PatternIndex {
  linalg::SparseMatrix A;
  std::vector<int> diag;  // value index of (i, i)
  std::vector<int> edge;  // value index of (lo, hi) for each topology edge
};

PatternIndex make_pattern(const Topology& topo) {
  const Eigen::Index n = topo.vertex_count();
  const auto& E = topo.edges();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(n + E.rows()));
  for (Eigen::Index i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);
  for (Eigen::Index e = 0; e < E.rows(); ++e) t.emplace_back(E(e, 0), E(e, 1), 0.0);
  PatternIndex p;
  p.A.resize(n, n);
  p.A.setFromTriplets(t.begin(), t.end());
  p.A.makeCompressed();
  const int* outer = p.A.outerIndexPtr();
  const int* inner = p.A.innerIndexPtr();
  auto find = [&](int row, int col) {
    const int* b = inner + outer[col];
    const int* e = inner + outer[col + 1];
    return static_cast<int>(std::lower_bound(b, e, row) - inner);
  };
  p.diag.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) p.diag[i] = find(static_cast<int>(i), static_cast<int>(i));
  p.edge.resize(static_cast<std::size_t>(E.rows()));
  for (Eigen::Index e = 0; e < E.rows(); ++e) p.edge[e] = find(E(e, 0), E(e, 1));
  return p;
}

int find_root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// K = D - W from edge weights w (one per topology edge).
void assemble(PatternIndex& p, const Topology& topo, const std::vector<double>& w) {
  double* x = p.A.valuePtr();
  const auto& E = topo.edges();
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    x[p.edge[e]] = -w[e];
    x[p.diag[E(e, 0)]] += w[e];
    x[p.diag[E(e, 1)]] += w[e];
  }
}

void mds_weights(const MatrixX3d& V, const Topology& topo, std::vector<double>& w, Eigen::VectorXd& m) {
  const auto& E = topo.edges();
  w.resize(static_cast<std::size_t>(E.rows()));
  m = Eigen::VectorXd::Zero(topo.vertex_count());
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const double len = (V.row(E(e, 0)) - V.row(E(e, 1))).norm();
    if (!(len > 0))
      throw MeshError("edge " + std::to_string(e) + " (vertices " + std::to_string(E(e, 0)) + ", " +
                      std::to_string(E(e, 1)) + ") has zero length: the MDS weight 1/|e| is undefined");
    w[e] = 1.0 / len;
    m[E(e, 0)] += 1.0;
    m[E(e, 1)] += 1.0;
  }
}

// Cotangent weights and Meyer et al.'s mixed Voronoi areas (their Fig. 4 rule: the Voronoi
// region of a non-obtuse triangle; half or a quarter of an obtuse one's area).
void lb_weights(const MatrixX3d& V, const Topology& topo, std::vector<double>& w, Eigen::VectorXd& m) {
  const auto& F = topo.faces();
  const auto& FE = topo.face_edges();
  w.assign(static_cast<std::size_t>(topo.edge_count()), 0.0);
  m = Eigen::VectorXd::Zero(topo.vertex_count());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = V.row(F(f, k)).transpose();
    const double area2 = (p[1] - p[0]).cross(p[2] - p[0]).norm();
    if (!(area2 > 0)) throw MeshError("face " + std::to_string(f) + " has zero area: cotangent weights are undefined");
    double cot[3], sq[3];  // cot[k]: angle at corner k; sq[k]: squared length of the edge opposite k
    bool obtuse[3];
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      const double dot = a.dot(b);
      cot[k] = dot / area2;  // |a x b| = area2
      obtuse[k] = dot < 0;
      sq[k] = (p[(k + 2) % 3] - p[(k + 1) % 3]).squaredNorm();
    }
    // Edge from corner k to k+1 is opposite corner k+2.
    for (int k = 0; k < 3; ++k) w[FE(f, k)] += 0.5 * cot[(k + 2) % 3];
    const double area = 0.5 * area2;
    const bool any_obtuse = obtuse[0] || obtuse[1] || obtuse[2];
    for (int k = 0; k < 3; ++k) {
      double a;
      if (!any_obtuse) {
        // (|e_k,k+1|^2 cot(angle at k+2) + |e_k,k+2|^2 cot(angle at k+1)) / 8
        a = (sq[(k + 2) % 3] * cot[(k + 2) % 3] + sq[(k + 1) % 3] * cot[(k + 1) % 3]) / 8.0;
      } else {
        a = obtuse[k] ? area / 2.0 : area / 4.0;
      }
      m[F(f, k)] += a;
    }
  }
}

}  // namespace

const char* kind_name(Kind kind) { return kind == Kind::MDS ? "MDS" : "Laplace-Beltrami"; }

void require_connected(const Topology& topo) {
  const Eigen::Index n = topo.vertex_count();
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  const auto& E = topo.edges();
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    used[E(e, 0)] = used[E(e, 1)] = 1;
    parent[find_root(parent, E(e, 0))] = find_root(parent, E(e, 1));
  }
  Eigen::Index components = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    if (!used[v]) throw MeshError("vertex " + std::to_string(v) + " is used by no face: its mass would be zero");
    components += find_root(parent, static_cast<int>(v)) == v;
  }
  if (components != 1)
    throw MeshError("the mesh has " + std::to_string(components) +
                    " connected components; a spectrum normalized by lambda_2 needs exactly one");
}

linalg::SparseMatrix pencil_pattern(const Topology& topology) { return make_pattern(topology).A; }

Pencil build_pencil(Kind kind, const MatrixX3d& V, const Topology& topology) {
  if (V.rows() != topology.vertex_count())
    throw TopologyError("positions have " + std::to_string(V.rows()) + " rows, the topology " +
                        std::to_string(topology.vertex_count()) + " vertices");
  if (!V.allFinite()) throw InvalidInputError("vertex positions are not all finite");
  require_connected(topology);
  std::vector<double> w;
  Pencil out;
  if (kind == Kind::MDS)
    mds_weights(V, topology, w, out.mass);
  else
    lb_weights(V, topology, w, out.mass);
  for (Eigen::Index v = 0; v < out.mass.size(); ++v)
    if (!(out.mass[v] > 0))
      throw MeshError("vertex " + std::to_string(v) + " has non-positive " +
                      (kind == Kind::MDS ? "degree" : "mixed Voronoi area"));
  PatternIndex p = make_pattern(topology);
  assemble(p, topology, w);
  out.K = std::move(p.A);
  return out;
}

}  // namespace mnk::spectrum
