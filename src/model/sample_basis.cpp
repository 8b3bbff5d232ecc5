#include "model/sample_basis.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "model/float16.h"

namespace mnk::model {

MatrixX3d SampleBasis::decode(const Eigen::Ref<const Eigen::VectorXf>& c) const {
  if (c.size() != rank()) throw InvalidInputError("a sample code needs " + std::to_string(rank()) + " coefficients");
  const Eigen::VectorXd flat = mean + (basis.matrix().transpose() * c).cast<double>();
  return Eigen::Map<const MatrixX3d>(flat.data(), vertex_count(), 3);
}

void SampleBasis::require_sample(Eigen::Index j) const {
  if (j < 0 || j >= sample_count()) throw InvalidInputError("sample " + std::to_string(j) + " does not exist");
}

MatrixX3d SampleBasis::body(Eigen::Index j) const {
  require_sample(j);
  return decode(coefficients.matrix().row(j).transpose());
}

std::vector<MatrixX3d> SampleBasis::bodies(const std::vector<Eigen::Index>& samples) const {
  Eigen::MatrixXf codes(rank(), static_cast<Eigen::Index>(samples.size()));
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const Eigen::Index s = samples[j];
    require_sample(s);
    codes.col(static_cast<Eigen::Index>(j)) = coefficients.matrix().row(s).transpose();
  }
  // The basis is the largest array of a model: read once for all samples, where decoding them
  // one by one would read it once each. Each coordinate is accumulated over the basis rows in
  // their order whatever the other samples are, so a sample's body does not depend on the batch
  // it was decoded in (a matrix product's blocking, which depends on the sizes, would: the
  // synthesizer's cached and fresh encodings must give the same body bit for bit). The columns
  // are taken in chunks whose accumulators stay in cache.
  constexpr Eigen::Index kChunk = 4096;
  const LazyFloatMatrix::ConstMap B = basis.matrix();  // a view: a const RowMatrixXf& would copy the 64 MB
  const Eigen::Index cols = B.cols(), n = codes.cols();
  Eigen::MatrixXf flat = Eigen::MatrixXf::Zero(cols, n);
  for (Eigen::Index c0 = 0; c0 < cols; c0 += kChunk) {
    const Eigen::Index width = std::min(kChunk, cols - c0);
    for (Eigen::Index i = 0; i < B.rows(); ++i) {
      const auto row = B.row(i).segment(c0, width).transpose();
      for (Eigen::Index j = 0; j < n; ++j) flat.col(j).segment(c0, width) += codes(i, j) * row;
    }
  }
  std::vector<MatrixX3d> out;
  out.reserve(samples.size());
  for (Eigen::Index j = 0; j < flat.cols(); ++j) {
    const Eigen::VectorXd body = mean + flat.col(j).cast<double>();
    out.emplace_back(Eigen::Map<const MatrixX3d>(body.data(), vertex_count(), 3));
  }
  return out;
}

MatrixX3d SampleBasis::blend(const std::vector<Eigen::Index>& samples, const std::vector<double>& weights) const {
  if (samples.size() != weights.size())
    throw InvalidInputError("a blend needs one weight per sample (" + std::to_string(samples.size()) + " samples, " +
                            std::to_string(weights.size()) + " weights)");
  Eigen::VectorXd code = Eigen::VectorXd::Zero(rank());
  double weight_sum = 0;
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const Eigen::Index s = samples[j];
    require_sample(s);
    code += weights[j] * coefficients.matrix().row(s).transpose().cast<double>();
    weight_sum += weights[j];
  }
  const Eigen::VectorXf c = code.cast<float>();
  const Eigen::VectorXd flat = weight_sum * mean + (basis.matrix().transpose() * c).cast<double>();
  return Eigen::Map<const MatrixX3d>(flat.data(), vertex_count(), 3);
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

namespace {

// The leading `count` eigenpairs (descending) of the symmetric positive semi-definite Gram
// matrix G. Small N: a dense solve. Large N (where a full dense eigendecomposition takes tens
// of minutes): subspace iteration from a fixed pseudo-random start, so the result is the same
// on every run; shape spaces have fast-decaying spectra, and the caller checks the code's
// actual error anyway.
void leading_eigenpairs(const Eigen::MatrixXd& G, Eigen::Index count, Eigen::VectorXd& lambda, Eigen::MatrixXd& U) {
  const Eigen::Index n = G.rows();
  if (n <= 600 || count >= n / 2) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(G);
    if (eig.info() != Eigen::Success) throw SolverError("the sample Gram matrix could not be diagonalized");
    lambda = eig.eigenvalues().reverse().head(count);
    U = eig.eigenvectors().rowwise().reverse().leftCols(count);
    return;
  }
  const Eigen::Index l = std::min(n, count + 16);
  Eigen::MatrixXd Q(n, l);
  uint64_t state = 0x9E3779B97F4A7C15ull;  // splitmix64
  for (Eigen::Index j = 0; j < l; ++j)
    for (Eigen::Index i = 0; i < n; ++i) {
      uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      Q(i, j) = static_cast<double>(z >> 11) / 9007199254740992.0 - 0.5;
    }
  auto orthonormal = [&](const Eigen::MatrixXd& Y) {
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(Y);
    return Eigen::MatrixXd(qr.householderQ() * Eigen::MatrixXd::Identity(n, l));
  };
  for (int it = 0; it < 4; ++it) Q = orthonormal(G * Q);
  const Eigen::MatrixXd T = Q.transpose() * G * Q;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(T);
  if (eig.info() != Eigen::Success) throw SolverError("the sample Gram matrix could not be diagonalized");
  lambda = eig.eigenvalues().reverse().head(count);
  U = Q * eig.eigenvectors().rowwise().reverse().leftCols(count);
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
  Eigen::VectorXd lambda;
  Eigen::MatrixXd U;
  leading_eigenpairs(gram, std::min<Eigen::Index>(n, options.max_rank), lambda, U);
  const double floor = std::max(lambda[0], 0.0) * 1e-14;
  Eigen::Index available = 0;
  while (available < lambda.size() && lambda[available] > floor) ++available;
  const Eigen::Index limit = std::max<Eigen::Index>(1, available);

  // Grow the rank geometrically until every sample is within tolerance (each try costs a few
  // N x 3#V x r products, so few tries matter more than the smallest possible rank).
  Eigen::Index r = std::min<Eigen::Index>(limit, 8);
  RowMatrixXf basis, coefficients;
  for (;;) {
    const Eigen::MatrixXd Ur = U.leftCols(r);
    const Eigen::VectorXd inv_sqrt = lambda.head(r).cwiseSqrt().cwiseInverse();
    basis = (inv_sqrt.asDiagonal() * Ur.transpose()).cast<float>() * centred;
    // Re-orthonormalize in double: float accumulation leaves rows slightly off unit length.
    Eigen::MatrixXd B = basis.cast<double>();
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(B.transpose());
    B = qr.householderQ() * Eigen::MatrixXd::Identity(dim, r);
    B.transposeInPlace();
    basis = B.cast<float>();
    if (options.half_precision_basis) {
      // Round the basis to float16 now, so that the coefficients fit and the errors measure
      // the basis the model file stores (float16 -> float32 -> float16 is exact).
      std::vector<std::uint16_t> half(static_cast<std::size_t>(basis.size()));
      encode_float16_array(basis.data(), half.size(), half.data());
      decode_float16_array(half.data(), half.size(), basis.data());
      // The rounded rows are not exactly orthonormal: least-squares coefficients.
      const Eigen::MatrixXd Bq = basis.cast<double>();
      const Eigen::MatrixXd gram_b = Bq * Bq.transpose();
      const Eigen::MatrixXd proj = (centred * basis.transpose()).cast<double>();
      coefficients = gram_b.ldlt().solve(proj.transpose()).transpose().cast<float>();
    } else {
      coefficients = centred * basis.transpose();
    }
    code_errors(centred, basis, coefficients, out.max_error_mm, out.rms_error_mm);
    if (out.max_error_mm <= options.tolerance_mm || r >= limit) break;
    r = std::min(limit, std::max(r + 4, r * 3 / 2));
  }
  out.basis = LazyFloatMatrix(std::move(basis));
  out.coefficients = LazyFloatMatrix(std::move(coefficients));
  return out;
}

}  // namespace mnk::model
