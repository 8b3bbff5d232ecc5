#include "model/sample_basis.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace mnk::model {

MatrixX3d SampleBasis::decode(const Eigen::Ref<const Eigen::VectorXf>& c) const {
  if (c.size() != rank()) throw InvalidInputError("a sample code needs " + std::to_string(rank()) + " coefficients");
  const Eigen::VectorXd flat = mean + (basis.transpose() * c).cast<double>();
  return Eigen::Map<const MatrixX3d>(flat.data(), vertex_count(), 3);
}

MatrixX3d SampleBasis::body(Eigen::Index j) const {
  if (j < 0 || j >= sample_count()) throw InvalidInputError("sample " + std::to_string(j) + " does not exist");
  return decode(coefficients.row(j).transpose());
}

namespace {

// Largest and RMS vertex distance between the samples and their code of rank r.
void code_errors(const RowMatrixXf& centred, const RowMatrixXf& basis, const RowMatrixXf& coeffs,
                 double& max_err, double& rms_err) {
  max_err = 0;
  double sum2 = 0;
  const Eigen::Index n = centred.rows(), nv = centred.cols() / 3;
  const Eigen::Index chunk = 256;
  for (Eigen::Index s = 0; s < n; s += chunk) {
    const Eigen::Index rows = std::min(chunk, n - s);
    const RowMatrixXf residual = centred.middleRows(s, rows) - coeffs.middleRows(s, rows) * basis;
    for (Eigen::Index i = 0; i < rows; ++i)
      for (Eigen::Index v = 0; v < nv; ++v) {
        const double d2 = residual.row(i).segment<3>(3 * v).cast<double>().squaredNorm();
        sum2 += d2;
        max_err = std::max(max_err, std::sqrt(d2));
      }
  }
  rms_err = std::sqrt(sum2 / static_cast<double>(n * nv));
}

}  // namespace

SampleBasis build_sample_basis(const RowMatrixXf& samples, const SampleBasisOptions& options) {
  const Eigen::Index n = samples.rows(), dim = samples.cols();
  if (n < 2) throw InvalidInputError("a sample basis needs at least 2 bodies, got " + std::to_string(n));
  if (dim == 0 || dim % 3 != 0) throw InvalidInputError("sample rows must hold 3 coordinates per vertex");
  if (!samples.allFinite()) throw InvalidInputError("sample positions contain NaN or infinity");
  if (!(options.tolerance_mm > 0) || options.max_rank < 1)
    throw InvalidInputError("sample basis tolerance must be > 0 and max_rank >= 1");

  SampleBasis out;
  out.mean = samples.cast<double>().colwise().mean().transpose();
  const RowMatrixXf centred = samples.rowwise() - out.mean.cast<float>().transpose();
  // Principal directions from the N by N Gram matrix (N is far smaller than 3 #V).
  const Eigen::MatrixXd gram = (centred * centred.transpose()).cast<double>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  if (eig.info() != Eigen::Success) throw SolverError("the sample Gram matrix could not be diagonalized");
  const Eigen::VectorXd lambda = eig.eigenvalues().reverse();
  const Eigen::MatrixXd U = eig.eigenvectors().rowwise().reverse();
  const double floor = std::max(lambda[0], 0.0) * 1e-14;
  Eigen::Index available = 0;
  while (available < n && lambda[available] > floor) ++available;
  const Eigen::Index limit = std::min<Eigen::Index>(available, options.max_rank);

  // Grow the rank until every sample is within tolerance.
  Eigen::Index r = std::min<Eigen::Index>(limit, 8);
  for (;;) {
    const Eigen::MatrixXd Ur = U.leftCols(r);
    const Eigen::VectorXd inv_sqrt = lambda.head(r).cwiseSqrt().cwiseInverse();
    out.basis = (inv_sqrt.asDiagonal() * Ur.transpose()).cast<float>() * centred;
    // Re-orthonormalize in double: float accumulation leaves rows slightly off unit length.
    Eigen::MatrixXd B = out.basis.cast<double>();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(B.transpose());
    B = qr.householderQ() * Eigen::MatrixXd::Identity(dim, r);
    B.transposeInPlace();
    out.basis = B.cast<float>();
    out.coefficients = (centred.cast<double>() * B.transpose()).cast<float>();
    code_errors(centred, out.basis, out.coefficients, out.max_error_mm, out.rms_error_mm);
    if (out.max_error_mm <= options.tolerance_mm || r >= limit) break;
    r = std::min(limit, std::max(r + 4, r * 5 / 4));
  }
  return out;
}

}  // namespace mnk::model
