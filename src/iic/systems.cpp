#include "iic/systems.h"

#include <Eigen/SparseCore>
#include <algorithm>
#include <string>

#include "core/error.h"

namespace mnk::iic {

std::vector<DualEdge> dual_edges(const Topology& topology) {
  const MatrixX2i& EF = topology.edge_faces();
  const MatrixX3i& FE = topology.face_edges();
  auto slot = [&](int32_t f, Eigen::Index e) {
    for (int8_t k = 0; k < 3; ++k)
      if (FE(f, k) == e) return k;
    throw InternalError("face_edges disagrees with edge_faces");
  };
  std::vector<DualEdge> out;
  out.reserve(static_cast<std::size_t>(topology.edge_count()));
  for (Eigen::Index e = 0; e < topology.edge_count(); ++e) {
    if (topology.is_boundary_edge(e)) continue;
    const int32_t L = EF(e, 0), R = EF(e, 1);
    out.push_back({static_cast<int32_t>(e), R, L, slot(R, e), slot(L, e)});
  }
  return out;
}

IndexedSystem::IndexedSystem(Pattern pattern, Eigen::Index n, const char* what)
    : pattern_(std::move(pattern)), free_index_(static_cast<std::size_t>(n), 0) {
  const std::string w(what);
  auto check_sorted = [&](const std::vector<int32_t>& v, const char* kind) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0 || v[i] >= n)
        throw InvalidInputError(std::string(kind) + " " + w + " index " + std::to_string(v[i]) +
                                " is outside [0, " + std::to_string(n) + ")");
      if (i > 0 && v[i] <= v[i - 1])
        throw InvalidInputError(std::string(kind) + " " + w + " " + std::to_string(v[i]) + " is repeated");
    }
  };
  check_sorted(pattern_.hard, "hard");
  check_sorted(pattern_.soft, "soft");
  if (pattern_.soft_weights.size() != pattern_.soft.size())
    throw InternalError("soft weights do not match soft indices");
  if (!(pattern_.uniform >= 0.0) || !std::isfinite(pattern_.uniform))
    throw InvalidInputError("uniform weight must be finite and >= 0");
  for (int32_t h : pattern_.hard) free_index_[static_cast<std::size_t>(h)] = -1;
  for (int32_t& fi : free_index_)
    if (fi == 0) fi = static_cast<int32_t>(n_free_++);
    else fi = -1;
  if (n_free_ == 0) throw InvalidInputError("every " + w + " is hard: nothing to solve for");
  soft_weight_ = Eigen::VectorXd::Constant(n_free_, pattern_.uniform);
  for (std::size_t i = 0; i < pattern_.soft.size(); ++i) {
    const double wt = pattern_.soft_weights[i];
    if (!(wt > 0.0) || !std::isfinite(wt))
      throw InvalidInputError("soft " + w + " weight " + std::to_string(wt) + " must be finite and > 0");
    const int32_t fi = free_index_[static_cast<std::size_t>(pattern_.soft[i])];
    if (fi < 0)
      throw InvalidInputError(w + " " + std::to_string(pattern_.soft[i]) + " is both hard and soft");
    soft_weight_[fi] += wt;
  }
}

void IndexedSystem::factorize(std::vector<Eigen::Triplet<double>>& triplets) {
  for (Eigen::Index i = 0; i < n_free_; ++i)
    if (soft_weight_[i] != 0.0) triplets.emplace_back(i, i, soft_weight_[i]);
  linalg::SparseMatrix A(n_free_, n_free_);
  A.setFromTriplets(triplets.begin(), triplets.end());
  A.makeCompressed();
  try {
    factor_.compute(A);
    rows_ = factor_.row_solver();
    const std::vector<int>& perm = rows_.permutation();
    factor_row_.resize(perm.size());
    for (std::size_t j = 0; j < perm.size(); ++j) factor_row_[static_cast<std::size_t>(perm[j])] = static_cast<int32_t>(j);
    element_row_ = free_index_;
    for (int32_t& i : element_row_)
      if (i >= 0) i = factor_row_[static_cast<std::size_t>(i)];
  } catch (const SolverError&) {
    throw SolverError("the constraints leave a part of the mesh free to move rigidly "
                      "(add a hard or soft constraint there, or check that the mesh is connected)");
  }
}

FaceSystem::FaceSystem(const Topology& topology, const std::vector<DualEdge>& dual, Pattern pattern)
    : IndexedSystem(std::move(pattern), topology.face_count(), "face") {
  degree_ = Eigen::VectorXd::Zero(n_free_);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(dual.size() * 2 + static_cast<std::size_t>(n_free_));
  for (const DualEdge& d : dual) {
    const int32_t r = free_index_[static_cast<std::size_t>(d.R)], l = free_index_[static_cast<std::size_t>(d.L)];
    if (r >= 0) degree_[r] += 1.0;
    if (l >= 0) degree_[l] += 1.0;
    if (r >= 0 && l >= 0) t.emplace_back(std::min(r, l), std::max(r, l), -1.0);
  }
  for (Eigen::Index i = 0; i < n_free_; ++i) t.emplace_back(i, i, degree_[i]);
  factorize(t);
  auto row_of = [&](int32_t face) { return element_row_[static_cast<std::size_t>(face)]; };
  std::vector<std::pair<int32_t, int32_t>> keyed;
  for (std::size_t d = 0; d < dual.size(); ++d) {
    const int32_t r = row_of(dual[d].R), l = row_of(dual[d].L);
    if (r >= 0 && l >= 0) keyed.emplace_back(l, static_cast<int32_t>(d));
  }
  std::sort(keyed.begin(), keyed.end());
  free_links_.reserve(keyed.size());
  for (const auto& kd : keyed) free_links_.push_back(kd.second);
  link_of_dual_.assign(dual.size(), -1);
  for (std::size_t k = 0; k < free_links_.size(); ++k)
    link_of_dual_[static_cast<std::size_t>(free_links_[k])] = static_cast<int32_t>(k);

  row_link_start_.assign(static_cast<std::size_t>(n_free_) + 1, 0);
  for (int32_t d : free_links_) {
    ++row_link_start_[static_cast<std::size_t>(row_of(dual[static_cast<std::size_t>(d)].L)) + 1];
    ++row_link_start_[static_cast<std::size_t>(row_of(dual[static_cast<std::size_t>(d)].R)) + 1];
  }
  for (Eigen::Index j = 0; j < n_free_; ++j)
    row_link_start_[static_cast<std::size_t>(j) + 1] += row_link_start_[static_cast<std::size_t>(j)];
  row_neighbour_.resize(2 * free_links_.size());
  link_slots_.resize(2 * free_links_.size());
  std::vector<int32_t> next(row_link_start_.begin(), row_link_start_.end() - 1);
  for (std::size_t k = 0; k < free_links_.size(); ++k) {
    const DualEdge& de = dual[static_cast<std::size_t>(free_links_[k])];
    const int32_t r = row_of(de.R), l = row_of(de.L);
    link_slots_[2 * k] = next[static_cast<std::size_t>(l)]++;
    link_slots_[2 * k + 1] = next[static_cast<std::size_t>(r)]++;
    row_neighbour_[static_cast<std::size_t>(link_slots_[2 * k])] = r;
    row_neighbour_[static_cast<std::size_t>(link_slots_[2 * k + 1])] = l;
  }
}

VertexSystem::VertexSystem(const Topology& topology, Pattern pattern)
    : IndexedSystem(std::move(pattern), topology.vertex_count(), "vertex") {
  const MatrixX2i& E = topology.edges();
  const MatrixX2i& EF = topology.edge_faces();
  Eigen::VectorXd diag = Eigen::VectorXd::Zero(n_free_);
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(E.rows() + n_free_));
  for (Eigen::Index e = 0; e < E.rows(); ++e) {
    const double w = (EF(e, 0) >= 0 ? 1.0 : 0.0) + (EF(e, 1) >= 0 ? 1.0 : 0.0);
    const int32_t a = free_index_[static_cast<std::size_t>(E(e, 0))], b = free_index_[static_cast<std::size_t>(E(e, 1))];
    if (a >= 0) diag[a] += w;
    if (b >= 0) diag[b] += w;
    if (a >= 0 && b >= 0) t.emplace_back(std::min(a, b), std::max(a, b), -w);
  }
  for (Eigen::Index i = 0; i < n_free_; ++i) t.emplace_back(i, i, diag[i]);
  factorize(t);
}

}  // namespace mnk::iic
