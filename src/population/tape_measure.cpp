#include "population/tape_measure.h"

#include "body/template.h"
#include "core/error.h"
#include "measure/tape.h"
#include "population/ansur_items.h"

namespace mnk::population {

TapeMeasure::TapeMeasure(const std::string& shared_dir, double density_kg_per_litre) : density_(density_kg_per_litre) {
  if (!(density_kg_per_litre > 0.5 && density_kg_per_litre < 1.5))
    throw InvalidInputError("body density " + std::to_string(density_kg_per_litre) + " kg/L is not in (0.5, 1.5)");
  auto tpl = std::make_shared<body::Template>(body::load_template(shared_dir));
  measure::DensityModel density;
  density.kg_per_litre = density_kg_per_litre;
  auto tape = std::make_shared<measure::Tape>(tpl->mesh.F, tpl->mesh.V.rows(), tpl->landmarks,
                                              measure::standard_items(), density);
  for (const auto& item : ansur_items()) {
    const int k = tape->find_item(item.id);
    if (k < 0) throw NotFoundError("the measurement tape has no item '" + item.id + "'");
    items_.push_back(k);
  }
  template_ = std::move(tpl);
  tape_ = std::move(tape);
}

Eigen::VectorXd TapeMeasure::operator()(const MatrixX3d& V_dm) const {
  const measure::MeasureResult r = tape_->measure(body::to_body_frame(V_dm, *template_), items_);
  Eigen::VectorXd f(static_cast<Eigen::Index>(items_.size()));
  for (std::size_t k = 0; k < items_.size(); ++k) {
    const auto& res = r.results[k];
    if (res.status != measure::ItemStatus::Ok)
      throw SolverError("the tape cannot take " + ansur_items()[k].id + " on this body (" +
                        measure::item_status_name(res.status) + "): " + res.message);
    f[static_cast<Eigen::Index>(k)] = res.value;
  }
  return f;
}

}  // namespace mnk::population
