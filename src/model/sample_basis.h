// The sample bodies of a model, coded linearly: body j = mean + coefficients.row(j) * basis
// (a truncated principal-component basis of the samples' vertex positions). It is the model
// file's sample encoding: MakeHuman-fitted bodies lie in a space of about a hundred dimensions,
// so the code is nearly lossless at a small fraction of the size of the raw positions.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "mesh/tri_mesh.h"
#include "model/lazy_float_matrix.h"

namespace mnk::model {

struct SampleBasisOptions {
  double tolerance_mm = 0.05;  // largest vertex error allowed over the samples
  int max_rank = 400;          // the basis never grows beyond this many components
  // Round the basis to float16 (half the file size; the errors are measured after rounding).
  bool half_precision_basis = true;
};

struct SampleBasis {
  Eigen::VectorXd mean;        // 3 #V: x0 y0 z0 x1 ...
  // r by 3 #V, orthonormal rows (to float16 precision when rounded). Loaded from a model file
  // it is decoded from float16 on first use (basis.matrix()).
  LazyFloatMatrix basis;
  LazyFloatMatrix coefficients;  // N by r
  double max_error_mm = 0;     // measured: largest vertex distance over all samples
  double rms_error_mm = 0;     // measured: RMS vertex distance over all samples

  Eigen::Index rank() const { return basis.rows(); }
  Eigen::Index sample_count() const { return coefficients.rows(); }
  Eigen::Index vertex_count() const { return mean.size() / 3; }
  // Positions of sample j (#V by 3).
  MatrixX3d body(Eigen::Index j) const;
  // Positions of several samples at once (one pass over the basis for all of them).
  // InvalidInputError for a sample out of range.
  std::vector<MatrixX3d> bodies(const std::vector<Eigen::Index>& samples) const;
  // Positions of the code c (length r).
  MatrixX3d decode(const Eigen::Ref<const Eigen::VectorXf>& c) const;
  // The linear blend sum_j weights[j] * body(samples[j]), formed in code space: the weighted
  // codes are summed first, so the basis is read once rather than once per sample (it is the
  // largest array of a model, tens of MB). InvalidInputError for a sample out of range or
  // mismatched lengths.
  MatrixX3d blend(const std::vector<Eigen::Index>& samples, const std::vector<double>& weights) const;

 private:
  void require_sample(Eigen::Index j) const;  // InvalidInputError unless 0 <= j < sample_count()
};

// samples: N by 3 #V positions (row j = body j flattened like `mean`). The rank is the
// smallest that meets options.tolerance_mm on every sample (checked on the stored float32
// code), or options.max_rank; the errors reached are reported in the result. InvalidInputError
// for fewer than 2 samples or non-finite positions.
SampleBasis build_sample_basis(const RowMatrixXf& samples, const SampleBasisOptions& options = {});

}  // namespace mnk::model
