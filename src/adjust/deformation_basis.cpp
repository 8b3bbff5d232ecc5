#include "adjust/deformation_basis.h"

#include <cmath>
#include <string>

#include "adjust/contacts.h"
#include "core/error.h"
#include "mesh/topology.h"
#include "spectrum/operators.h"
#include "spectrum/sliced_eigensolver.h"

namespace mnk::adjust {

namespace {

// An eigenfunction's parts under the mirror: even (f + f o m) / 2 and odd (f - f o m) / 2.
void split_parity(const Eigen::VectorXd& f, const std::vector<int32_t>& mirror, Eigen::VectorXd& even,
                  Eigen::VectorXd& odd) {
  const Eigen::Index n = f.size();
  even.resize(n);
  odd.resize(n);
  for (Eigen::Index v = 0; v < n; ++v) {
    const double fm = f[mirror[static_cast<std::size_t>(v)]];
    even[v] = 0.5 * (f[v] + fm);
    odd[v] = 0.5 * (f[v] - fm);
  }
}

// The cotangent pencil of `mesh` with a spring of weight w between each contact pair:
// K + w sum (e_u - e_v)(e_u - e_v)^T, upper triangle, compressed.
spectrum::Pencil glued_pencil(const TriMesh& mesh, const std::vector<std::pair<int32_t, int32_t>>& pairs, double w) {
  const Topology topo(mesh.F, mesh.V.rows());
  spectrum::require_connected(topo);
  spectrum::Pencil p = spectrum::build_pencil(spectrum::Kind::LaplaceBeltrami, mesh.V, topo);
  if (pairs.empty()) return p;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(p.K.nonZeros()) + 3 * pairs.size());
  for (Eigen::Index c = 0; c < p.K.outerSize(); ++c)
    for (linalg::SparseMatrix::InnerIterator it(p.K, c); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (const auto& [u, v] : pairs) {
    t.emplace_back(u, u, w);
    t.emplace_back(v, v, w);
    t.emplace_back(std::min(u, v), std::max(u, v), -w);
  }
  linalg::SparseMatrix K(p.K.rows(), p.K.cols());
  K.setFromTriplets(t.begin(), t.end());
  K.makeCompressed();
  p.K = std::move(K);
  return p;
}

Eigen::VectorXd rms_normalized(const Eigen::VectorXd& f) {
  const double rms = std::sqrt(f.squaredNorm() / static_cast<double>(f.size()));
  return f / rms;
}

}  // namespace

DeformationBasis::DeformationBasis(const TriMesh& reference, const std::vector<int32_t>& mirror,
                                   const BasisOptions& options)
    : options_(options) {
  const Eigen::Index nv = reference.V.rows();
  if (options.eigenfunctions < kMinEigenfunctions || options.eigenfunctions > kMaxEigenfunctions)
    throw RangeError("the deformation basis needs " + std::to_string(kMinEigenfunctions) + " to " +
                     std::to_string(kMaxEigenfunctions) + " eigenfunctions, not " +
                     std::to_string(options.eigenfunctions));
  if (options.energy_order < 1 || options.energy_order > 2)
    throw RangeError("the energy order must be 1 (membrane) or 2 (thin plate), not " +
                     std::to_string(options.energy_order));
  if (options.symmetric) {
    if (static_cast<Eigen::Index>(mirror.size()) != nv)
      throw InvalidInputError("a symmetric deformation basis needs a mirror map of " + std::to_string(nv) +
                              " vertices, got " + std::to_string(mirror.size()));
    for (int32_t m : mirror)
      if (m < 0 || m >= nv) throw InvalidInputError("the mirror map names vertex " + std::to_string(m));
  }
  if (!(options.contact_radius >= 0) || !(options.glue_weight > 0))
    throw RangeError("contact_radius must be >= 0 and glue_weight > 0");
  if (options.eigenfunctions + 2 >= nv)
    throw RangeError(std::to_string(options.eigenfunctions) + " eigenfunctions of a mesh of " + std::to_string(nv) +
                     " vertices");
  check_indices_and_finite(reference);
  // Facing surfaces closer than the radius: normals at more than ~110 degrees.
  const auto pairs = options.contact_radius > 0 ? contact_pairs(reference, options.contact_radius, -0.35)
                                                : std::vector<std::pair<int32_t, int32_t>>{};
  glued_ = pairs.size();
  const spectrum::Pencil pencil = glued_pencil(reference, pairs, options.glue_weight);
  spectrum::SliceOptions slice;
  slice.want_vectors = true;
  spectrum::SlicedEigensolver solver(pencil.K);
  // The constant, then `eigenfunctions` nontrivial ones.
  struct {
    Eigen::VectorXd eigenvalues;
    Eigen::MatrixXd eigenvectors;
  } sp;
  {
    spectrum::SlicedEigs e = solver.smallest(pencil, options.eigenfunctions + 1, slice);
    sp.eigenvalues = std::move(e.values);
    sp.eigenvectors = std::move(e.vectors);
  }

  // Per axis, the eigenfunctions (projected to their parity when symmetric) that move it.
  std::vector<Eigen::VectorXd> cols[3];
  std::vector<double> lambdas[3];
  const double lambda1 = sp.eigenvalues[1];
  if (!(lambda1 > 0)) throw MeshError("the reference body's first nontrivial eigenvalue is not positive");
  Eigen::VectorXd even, odd;
  for (int k = 1; k <= options.eigenfunctions; ++k) {
    const Eigen::VectorXd f = sp.eigenvectors.col(k);
    const double lambda = sp.eigenvalues[k];
    if (!options.symmetric) {
      for (int a = 0; a < 3; ++a) cols[a].push_back(rms_normalized(f)), lambdas[a].push_back(lambda);
      continue;
    }
    split_parity(f, mirror, even, odd);
    // x moves by odd functions, y and z by even ones (d_x(m(v)) = -d_x(v), d_y, d_z equal).
    if (even.squaredNorm() >= odd.squaredNorm()) {
      for (int a : {1, 2}) cols[a].push_back(rms_normalized(even)), lambdas[a].push_back(lambda);
    } else {
      cols[0].push_back(rms_normalized(odd)), lambdas[0].push_back(lambda);
    }
  }
  Eigen::Index total = 0;
  for (int a = 0; a < 3; ++a) total += static_cast<Eigen::Index>(cols[a].size());
  weights_.resize(total);
  eigenvalues_.resize(total);
  Eigen::Index j = 0;
  for (int a = 0; a < 3; ++a) {
    first_[a] = j;
    functions_[a].resize(nv, static_cast<Eigen::Index>(cols[a].size()));
    for (std::size_t i = 0; i < cols[a].size(); ++i, ++j) {
      functions_[a].col(static_cast<Eigen::Index>(i)) = cols[a][i];
      eigenvalues_[j] = lambdas[a][i];
      weights_[j] = std::pow(lambdas[a][i] / lambda1, options.energy_order);
      axis_.push_back(a);
    }
  }
  first_[3] = j;
}

MatrixX3d DeformationBasis::displacement(const Eigen::VectorXd& c) const {
  if (c.size() != mode_count())
    throw InvalidInputError("a coefficient vector of " + std::to_string(c.size()) + " entries for " +
                            std::to_string(mode_count()) + " modes");
  MatrixX3d D(vertex_count(), 3);
  for (int a = 0; a < 3; ++a) D.col(a).noalias() = functions_[a] * c.segment(first_[a], first_[a + 1] - first_[a]);
  return D;
}

Eigen::VectorXd DeformationBasis::project(const MatrixX3d& G) const {
  if (G.rows() != vertex_count())
    throw TopologyError("a field of " + std::to_string(G.rows()) + " vertices for a basis of " +
                        std::to_string(vertex_count()));
  Eigen::VectorXd g(mode_count());
  for (int a = 0; a < 3; ++a)
    g.segment(first_[a], first_[a + 1] - first_[a]).noalias() = functions_[a].transpose() * G.col(a);
  return g;
}

Eigen::VectorXd DeformationBasis::project(const measure::VertexGradient& g) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(mode_count());
  const auto& vs = g.vertices();
  const auto& ds = g.derivatives();
  for (int a = 0; a < 3; ++a) {
    auto seg = out.segment(first_[a], first_[a + 1] - first_[a]);
    for (std::size_t i = 0; i < vs.size(); ++i) {
      if (vs[i] < 0 || vs[i] >= vertex_count())
        throw TopologyError("a gradient names vertex " + std::to_string(vs[i]) + " of " + std::to_string(vertex_count()));
      if (ds[i][a] != 0) seg.noalias() += ds[i][a] * functions_[a].row(vs[i]).transpose();
    }
  }
  return out;
}

double DeformationBasis::energy(const Eigen::VectorXd& c) const {
  return c.dot(weights_.cwiseProduct(c));
}

}  // namespace mnk::adjust
