// The learned shape model of thesis ch. 8, in memory: per gender, the sample bodies (as a
// linear code), their body sizes, the shape manifold learned on their MDS descriptors, the
// piecewise RBF map from body sizes to shape parameters, and the population statistics that
// complete partial inputs. A ShapeModel is immutable once built or loaded and may be shared by
// any number of threads.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "manifold/shape_manifold.h"
#include "core/shared_matrix.h"
#include "measure/items.h"
#include "measure/landmarks.h"
#include "measure/tape.h"
#include "model/refinement_prior.h"
#include "model/sample_basis.h"
#include "reparam/piecewise_rbf.h"
#include "synth/gaussian_completion.h"

namespace mnk::model {

enum class Gender { Female = 0, Male = 1 };
const char* gender_name(Gender g);

struct GenderModel {
  Gender gender = Gender::Female;
  std::vector<int32_t> samples;   // indices into ShapeModel::samples (and subject_ids)
  // #samples by #size_items: the samples' body sizes as their people's survey values (the
  // tape's value on the body where the survey has no column). In place in the file when loaded.
  SharedMatrix<RowMatrix> sizes;
  // Accepted request range per size item: the samples' measured sizes and the gender's train
  // people's survey values together.
  Eigen::VectorXd size_min, size_max;
  manifold::ShapeManifold manifold;    // learned on the samples' MDS descriptors
  reparam::PiecewiseRbf map;           // standardized body sizes -> shape parameters
  std::unique_ptr<synth::GaussianCompletion> completion;  // over `sizes`
  // The tape of this gender: the template's landmarks and item definitions with this
  // gender's body density (weight = density x volume).
  measure::DensityModel density;
  std::shared_ptr<const measure::Tape> tape;
  RefinementPrior refine;  // rows/columns: size items 1.. (every size item but age)
};

struct ShapeModel {
  // The template: topology of every body, its landmarks and the measurement definitions
  // (each gender's tape is built from them).
  MatrixX3i faces;
  measure::LandmarkSet landmarks;
  std::vector<measure::ItemDef> items;

  // Body-size inputs of the model, in this order: ids of `items` ("age" first).
  std::vector<std::string> size_items;

  SampleBasis samples;               // every sample body of both genders
  std::vector<int64_t> subject_ids;  // per sample
  std::array<GenderModel, 2> genders;

  std::vector<std::pair<std::string, std::string>> provenance;  // sorted by key

  const GenderModel& gender(Gender g) const { return genders[static_cast<int>(g)]; }
  // Index of a size item id, or -1.
  int size_index(const std::string& id) const;
};

}  // namespace mnk::model
