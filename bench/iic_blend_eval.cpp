// How the IIC blend of sample bodies (thesis ch. 4) differs from the linear vertex blend of the
// same bodies and weights, on a model file's samples (MANIKIN_MODEL, default models/default.mnk):
// for `sets` random same-gender sets of n bodies with equal weights, the RMS and largest vertex
// distance after rigid alignment, the stature of both blends against the mean of the members'
// statures, and how far each blend's edge lengths are from the blended (mean) lengths.
//
// Decoded three ways: the default (QR orthonormalization), SVD, and SVD with 3 refinement rounds
// (thesis 4.1.2).
//
//   build/bench/iic_blend_eval [sets=20]
#include <Eigen/SVD>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "iic/blend.h"
#include "iic/decode.h"
#include "iic/encode.h"
#include "model/model_file.h"
#include "model/model_store.h"

using namespace mnk;

namespace {

// Rigid (Kabsch) alignment of P onto Q (P is replaced by it), then the RMS and largest vertex
// distance.
void distance(MatrixX3d& P, const MatrixX3d& Q, double& rms, double& largest) {
  const Eigen::RowVector3d cp = P.colwise().mean(), cq = Q.colwise().mean();
  const MatrixX3d Pc = P.rowwise() - cp, Qc = Q.rowwise() - cq;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Pc.transpose() * Qc, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) D(2, 2) = -1;
  const MatrixX3d A = Pc * (svd.matrixV() * D * svd.matrixU().transpose()).transpose();
  const Eigen::VectorXd d = (A - Qc).rowwise().norm();
  rms = std::sqrt(d.squaredNorm() / static_cast<double>(d.size()));
  largest = d.maxCoeff();
  P = A.rowwise() + cq;
}

double height(const MatrixX3d& V) { return V.col(1).maxCoeff() - V.col(1).minCoeff(); }

}  // namespace

int main(int argc, char** argv) {
  const int sets = argc > 1 ? std::atoi(argv[1]) : 20;
  const char* env = std::getenv("MANIKIN_MODEL");
  const std::string path = env && *env ? env : std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  const auto model = model::load_shape_model(model::ModelFile::open(path));
  const auto topo = std::make_shared<const iic::IicTopology>(model->faces, model->samples.vertex_count());
  iic::Decoder decoder(topo);
  std::printf("model %s\n", path.c_str());
  std::printf("decode,n,sets,rms_mm,largest_mm,height_iic_minus_mean_mm,height_linear_minus_mean_mm,"
              "length_error_iic,length_error_linear,decode_ms\n");
  const char* names[3] = {"qr", "svd", "svd+refine3"};
  for (int variant = 0; variant < 3; ++variant)
  for (int n : {2, 8}) {
    iic::DecodeOptions options;
    if (variant > 0) options.orthonormalization = iic::Orthonormalization::SVD;
    if (variant == 2) options.refine_max_iterations = 3;
    double ms = 0;
    std::mt19937_64 rng(1);  // the same sets for every decode
    double rms = 0, largest = 0, dh_iic = 0, dh_lin = 0, le_iic = 0, le_lin = 0;
    for (int s = 0; s < sets; ++s) {
      const model::GenderModel& gm = model->genders[static_cast<std::size_t>(s % 2)];
      std::uniform_int_distribution<std::size_t> pick(0, gm.samples.size() - 1);
      std::vector<iic::Coordinates> coords;
      MatrixX3d linear = MatrixX3d::Zero(model->samples.vertex_count(), 3);
      double mean_height = 0;
      for (int j = 0; j < n; ++j) {
        const MatrixX3d V = model->samples.body(gm.samples[pick(rng)]);
        coords.push_back(iic::encode(topo->topology(), V));
        linear += V / n;
        mean_height += height(V) / n;
      }
      std::vector<const iic::Coordinates*> ptrs;
      for (const auto& c : coords) ptrs.push_back(&c);
      const iic::Coordinates blended = iic::blend(ptrs, std::vector<double>(static_cast<std::size_t>(n), 1.0 / n));
      const auto t0 = std::chrono::steady_clock::now();
      MatrixX3d V = decoder.decode(blended, options);
      ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / sets;
      double r = 0, l = 0;
      distance(V, linear, r, l);
      rms += r / sets;
      largest = std::max(largest, l);
      dh_iic += (height(V) - mean_height) / sets;
      dh_lin += (height(linear) - mean_height) / sets;
      le_iic += iic::length_error(topo->topology(), blended, V) / sets;
      le_lin += iic::length_error(topo->topology(), blended, linear) / sets;
    }
    std::printf("%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%.5f,%.5f,%.0f\n", names[variant], n, sets, rms, largest, dh_iic, dh_lin,
                le_iic, le_lin, ms);
  }
  return 0;
}
