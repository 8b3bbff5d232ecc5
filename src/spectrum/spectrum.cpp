#include "spectrum/spectrum.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace mnk::spectrum {

namespace {

void check_k(int k, Eigen::Index n_vertices) {
  if (k < 1) throw RangeError("spectrum length k must be at least 1, got " + std::to_string(k));
  if (static_cast<Eigen::Index>(k) + 2 >= n_vertices)
    throw RangeError("k = " + std::to_string(k) + " needs lambda_1 .. lambda_" + std::to_string(k + 2) +
                     " of a mesh with " + std::to_string(n_vertices) + " vertices; k must be below " +
                     std::to_string(n_vertices > 2 ? n_vertices - 2 : 0));
}

SliceOptions slice_options(const SpectrumOptions& o) {
  SliceOptions s;
  s.slicing = o.slicing;
  s.slice_size = o.slice_size;
  s.want_vectors = o.want_vectors;
  s.verify = o.verify;
  s.tol = o.want_vectors ? std::min(o.tol, 1e-9) : o.tol;
  return s;
}

Spectrum finish(Kind kind, SlicedEigs&& e) {
  Spectrum s;
  s.kind = kind;
  s.descriptor = normalized_descriptor(e.values);
  s.eigenvalues = std::move(e.values);
  s.eigenvectors = std::move(e.vectors);
  s.stats = e.stats;
  return s;
}

}  // namespace

Eigen::VectorXd normalized_descriptor(const Eigen::VectorXd& eigenvalues) {
  if (eigenvalues.size() < 3) throw InvalidInputError("a descriptor needs at least 3 eigenvalues");
  const double l2 = eigenvalues[1];
  if (!(l2 > 1e-12 * eigenvalues[eigenvalues.size() - 1]))
    throw MeshError("lambda_2 = " + std::to_string(l2) + " is not positive: the spectrum cannot be normalized");
  return eigenvalues.tail(eigenvalues.size() - 2) / l2;
}

Spectrum compute_spectrum(const TriMesh& mesh, const SpectrumOptions& options) {
  check_indices_and_finite(mesh);
  check_k(options.k, mesh.V.rows());
  const Topology topology(mesh.F, mesh.V.rows());
  const Pencil pencil = build_pencil(options.kind, mesh.V, topology);
  SlicedEigensolver solver(pencil.K);
  return finish(options.kind, solver.smallest(pencil, options.k + 2, slice_options(options)));
}

namespace {
linalg::SparseMatrix connected_pattern(const Topology& topology) {
  require_connected(topology);
  return pencil_pattern(topology);
}
}  // namespace

struct SpectrumBatch::State {
  Topology topology;
  SpectrumOptions options;
  bool warm_start;
  SlicedEigensolver solver;  // analyses the topology's pattern once for all bodies
  SlicePlan plan;
  State(const MatrixX3i& F, Eigen::Index n, const SpectrumOptions& o, bool warm)
      : topology(F, n), options(o), warm_start(warm), solver(connected_pattern(topology)) {}
};

SpectrumBatch::SpectrumBatch(const MatrixX3i& faces, Eigen::Index n_vertices, const SpectrumOptions& options,
                             bool warm_start) {
  check_k(options.k, n_vertices);
  state_ = std::make_unique<State>(faces, n_vertices, options, warm_start);
}

SpectrumBatch::~SpectrumBatch() = default;
SpectrumBatch::SpectrumBatch(SpectrumBatch&&) noexcept = default;
SpectrumBatch& SpectrumBatch::operator=(SpectrumBatch&&) noexcept = default;

Spectrum SpectrumBatch::compute(const MatrixX3d& V) {
  State& s = *state_;
  const Pencil pencil = build_pencil(s.options.kind, V, s.topology);
  SlicedEigs e = s.solver.smallest(pencil, s.options.k + 2, slice_options(s.options),
                                   s.warm_start && !s.plan.empty() ? &s.plan : nullptr, s.warm_start);
  if (s.warm_start) s.plan = std::move(e.plan);
  return finish(s.options.kind, std::move(e));
}

void SpectrumBatch::reset_warm_start() { state_->plan = SlicePlan(); }
const Topology& SpectrumBatch::topology() const { return state_->topology; }

}  // namespace mnk::spectrum
