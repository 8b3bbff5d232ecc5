#include "population/protocol_adjustment.h"

#include "body/protocol_tape.h"
#include "body/template.h"
#include "core/error.h"
#include "measure/tape.h"
#include "population/density.h"
#include "skeleton/body_rig.h"

namespace mnk::population {

namespace {

std::unique_ptr<const adjust::Adjuster> make_adjuster(const body::Template& t, const skeleton::BodyRig& rig,
                                                      double density,
                                                      const std::shared_ptr<const adjust::DeformationBasis>& basis,
                                                      const adjust::AdjusterOptions& options) {
  measure::DensityModel d;
  d.kg_per_litre = density;
  auto tape = std::make_shared<const measure::Tape>(body::protocol_tape(t, rig, d));
  auto measurer = std::make_shared<const adjust::TapeMeasurer>(tape, t.mesh.V.rows());
  return std::make_unique<const adjust::Adjuster>(measurer, basis, t.mesh, options);
}

}  // namespace

ProtocolAdjustment::ProtocolAdjustment(const std::string& shared_dir, const ProtocolAdjustmentOptions& options)
    : options_(options), template_(std::make_shared<const body::Template>(body::load_template(shared_dir))) {
  const skeleton::BodyRig rig = skeleton::load_body_rig(shared_dir);
  auto basis = std::make_shared<const adjust::DeformationBasis>(template_->mesh, template_->mirror, options.basis);
  female_ = make_adjuster(*template_, rig, kDefaultDensityFemale, basis, options.adjuster);
  male_ = make_adjuster(*template_, rig, kDefaultDensityMale, basis, options.adjuster);
  for (const auto& item : measure::protocol_items())
    if (!item.ansur_column.empty()) {
      ids_.push_back(item.id);
      columns_.push_back(item.ansur_column);
      scales_.push_back(item.ansur_scale);
    }
}

ProtocolAdjustment::~ProtocolAdjustment() = default;

std::vector<double> ProtocolAdjustment::targets(const io::AnsurTable& table, const io::AnsurSubject& s) const {
  std::vector<double> out(ids_.size());
  for (std::size_t k = 0; k < ids_.size(); ++k) out[k] = s.values[table.column(columns_[k])] * scales_[k];
  return out;
}

MatrixX3d ProtocolAdjustment::to_body_frame(const MatrixX3d& V_dm) const { return body::to_body_frame(V_dm, *template_); }

ProtocolAdjusted ProtocolAdjustment::adjust(const MatrixX3d& V_dm, bool male, const std::vector<double>& targets) const {
  if (targets.size() != ids_.size())
    throw InvalidInputError("protocol adjustment: " + std::to_string(targets.size()) + " targets for " +
                            std::to_string(ids_.size()) + " items");
  adjust::AdjustRequest request;
  request.unnamed = adjust::ItemMode::Free;
  request.tolerance_fraction = options_.tolerance_fraction;
  request.max_iterations = options_.max_iterations;
  request.check_intersections = options_.check_intersections;
  request.repair_intersections = true;  // 93 targets: a thin feature may fold; repair it locally
  // An item the tape cannot take on the fitted body (a search range the fit left empty) is left
  // free, and its report says so, rather than losing the person.
  request.free_unmeasurable = true;
  for (std::size_t k = 0; k < ids_.size(); ++k) request.items.push_back({ids_[k], adjust::ItemMode::Target, targets[k], options_.target_weight});
  ProtocolAdjusted out;
  out.result = (male ? *male_ : *female_).adjust(body::to_body_frame(V_dm, *template_), request);
  out.V_dm = out.result.V;
  out.V_dm.col(1).array() -= template_->y_shift;
  out.V_dm /= template_->scale;
  return out;
}

}  // namespace mnk::population
