// Baseline 2: a linear shape model, the "existing method" the thesis argues against. PCA of
// the train population's bodies (vertex positions in the body frame) keeps `rank` components;
// a ridge regression maps [male, given items] to the PCA coefficients (pooled over both
// genders, with gender as an input, so that it also works when one gender has few bodies);
// body = mean + basis * coefficients, then measured with the tape like any produced body.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "eval/linear_fit.h"
#include "eval/method.h"
#include "eval/subjects.h"
#include "measure/tape.h"
#include "mesh/tri_mesh.h"

namespace mnk::body {
struct Template;
}

namespace mnk::eval {

struct TrainingBody {
  Subject person;  // the person's real values (regression inputs)
  MatrixX3d V;     // the body fitted to them, body frame, mm
};

// The train-split bodies of a population file (population/population_file.h), converted from
// decimetres to the body frame of `tmpl`; at most max_bodies (0: all), spread evenly over the
// file. An unfinished file is accepted. InvalidInputError when its vertex count is not the
// template's, NotFoundError when a record's subject is not in `table`.
std::vector<TrainingBody> load_training_bodies(const std::string& population_path, const body::Template& tmpl,
                                               const io::AnsurTable& table, std::size_t max_bodies);

struct ShapeModel {
  Eigen::VectorXd mean;         // 3 #V, vertex-major (x0 y0 z0 x1 ...)
  Eigen::MatrixXd basis;        // 3 #V x rank, orthonormal columns
  Eigen::MatrixXd scores;       // #bodies x rank: the training bodies' coefficients
  double explained = 0;         // share of the total variance the rank keeps
  MatrixX3d decode(const Eigen::VectorXd& coefficients) const;
};

// PCA by the eigen-decomposition of the bodies' Gram matrix (#bodies^2 memory, #bodies^2 #V
// time). rank is clamped to #bodies - 1. InvalidInputError for fewer than 2 bodies or
// different vertex counts.
ShapeModel fit_shape_model(const std::vector<TrainingBody>& bodies, int rank);

struct PcaOptions {
  int rank = 40;             // PCA components kept
  double ridge_lambda = 1.0; // on standardised inputs (Z^T Z has N on its diagonal)
};

class PcaBaseline : public Method {
 public:
  // Tapes built for the template topology, one per gender (their weight densities differ);
  // shared, not copied.
  PcaBaseline(const std::vector<TrainingBody>& bodies, std::shared_ptr<const measure::Tape> female_tape,
              std::shared_ptr<const measure::Tape> male_tape, PcaOptions options = {});
  std::string name() const override { return "pca" + std::to_string(model_.basis.cols()); }
  std::string description() const override;
  Prediction predict(bool male, const std::vector<int>& given_items, const Eigen::VectorXd& given_values) override;
  const ShapeModel& model() const { return model_; }

 private:
  const AffineMap& fit(const std::vector<int>& sorted_given);

  ShapeModel model_;
  std::vector<Subject> people_;  // the training bodies' people, row order of model_.scores
  std::shared_ptr<const measure::Tape> tape_[2];  // [male]
  PcaOptions options_;
  std::map<std::vector<int>, AffineMap> cache_;
};

}  // namespace mnk::eval
