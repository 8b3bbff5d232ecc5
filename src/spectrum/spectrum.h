// Shape spectra of triangle meshes (thesis ch. 5): the metric dependent signature (MDS, eq.
// 5.10-5.11) and, for comparison, the cotangent Laplace-Beltrami spectrum, both normalized as
// Lambda = [lambda_3 ... lambda_{k+2}] / lambda_2.
#pragma once

#include <Eigen/Core>
#include <memory>

#include "mesh/topology.h"
#include "mesh/tri_mesh.h"
#include "spectrum/operators.h"
#include "spectrum/sliced_eigensolver.h"

namespace mnk::spectrum {

struct SpectrumOptions {
  Kind kind = Kind::MDS;
  int k = 500;                // descriptor length (the thesis' 500); needs k + 2 < #V
  bool want_vectors = false;  // eigenvectors (spectral reconstruction, thesis Fig. 5.7)
  bool slicing = true;        // false: one shift-invert run for all k + 2 values (slow baseline)
  int slice_size = 32;        // eigenvalues per slice, >= 4 (24-40 measured best on the body)
  bool verify = true;         // inertia check that no eigenvalue below lambda_{k+2} was missed
  // ARPACK residual tolerance (see SliceOptions::tol); 0 = machine precision. Measured on the
  // MakeHuman body (k = 100 and 500), 1e-5 leaves eigenvalues within ~2e-12 (relative) of a
  // machine-precision solve and saves ~10% of the solves of 1e-9; 1e-4 gives ~1e-9, 1e-3 ~3e-8.
  // Eigenvectors are only about tol accurate: with want_vectors, min(tol, 1e-9) is used.
  double tol = 1e-5;
};

struct Spectrum {
  Kind kind = Kind::MDS;
  Eigen::VectorXd eigenvalues;   // lambda_1 ... lambda_{k+2} ascending (lambda_1 = 0 up to rounding)
  Eigen::VectorXd descriptor;    // Lambda, k values
  Eigen::MatrixXd eigenvectors;  // #V by k + 2, M-orthonormal, when asked for
  SliceStats stats;
};

// Throws RangeError when k < 1 or k + 2 >= #V; the errors of Topology and build_pencil for
// meshes without a spectrum; ConvergenceError (naming how many values converged) when ARPACK
// fails.
Spectrum compute_spectrum(const TriMesh& mesh, const SpectrumOptions& options = {});

// Spectra of many bodies of one topology (a model build computes thousands): the topology and
// the symbolic analysis are made once. With warm_start each body starts from the previous
// body's shifts and, per slice, the sum of its eigenvectors; measured on MakeHuman bodies this
// saves ~3% of the solves but costs more in computing the vectors, hence off by default.
// Not thread-safe; use one batch per thread.
class SpectrumBatch {
 public:
  SpectrumBatch(const MatrixX3i& faces, Eigen::Index n_vertices, const SpectrumOptions& options = {},
                bool warm_start = false);
  ~SpectrumBatch();
  SpectrumBatch(SpectrumBatch&&) noexcept;
  SpectrumBatch& operator=(SpectrumBatch&&) noexcept;

  // V #V by 3 positions on the batch's topology (TopologyError otherwise).
  Spectrum compute(const MatrixX3d& V);
  // Forget the previous body (the next compute starts cold).
  void reset_warm_start();
  const Topology& topology() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// Lambda from raw eigenvalues lambda_1..lambda_{k+2}; MeshError when lambda_2 is not positive.
Eigen::VectorXd normalized_descriptor(const Eigen::VectorXd& eigenvalues);

}  // namespace mnk::spectrum
