#include "fit/fit_space.h"

#include "core/error.h"

namespace mnk::fit {

void ethnic_mix_for_race(int dod_race, makehuman::MacroParams& m) {
  m.african = m.asian = m.caucasian = 0.0;
  switch (dod_race) {
    case 1: m.caucasian = 1.0; break;
    case 2: m.african = 1.0; break;
    case 4:
    case 6: m.asian = 1.0; break;
    default: m.african = m.asian = m.caucasian = 1.0 / 3.0; break;
  }
}

FitSpace::FitSpace(std::size_t local_count) : local_count_(local_count) {
  lower_ = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(size()), -1.0);
  upper_ = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(size()), 1.0);
  lower_.head(kMacroCount).setZero();
}

Eigen::VectorXd FitSpace::neutral() const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(size()));
  x.head(kMacroCount).setConstant(0.5);
  return x;
}

Eigen::VectorXd FitSpace::project(const Eigen::VectorXd& x) const { return x.cwiseMax(lower_).cwiseMin(upper_); }

makehuman::BodyParams FitSpace::params(const SubjectFacts& facts, const Eigen::VectorXd& x) const {
  if (static_cast<std::size_t>(x.size()) != size())
    throw RangeError("fit vector has " + std::to_string(x.size()) + " entries, expected " + std::to_string(size()));
  makehuman::BodyParams p;
  p.macro.gender = facts.male ? 1.0 : 0.0;
  p.macro.age = makehuman::age_slider_from_years(facts.age_years);
  ethnic_mix_for_race(facts.dod_race, p.macro);
  p.macro.muscle = x[kMuscle];
  p.macro.weight = x[kWeight];
  p.macro.height = x[kHeight];
  p.macro.proportions = x[kProportions];
  p.local.assign(x.data() + kMacroCount, x.data() + x.size());
  return p;
}

Eigen::VectorXd FitSpace::x_of(const makehuman::BodyParams& p) const {
  if (p.local.size() != local_count_)
    throw RangeError("BodyParams has " + std::to_string(p.local.size()) + " local sliders, expected " +
                     std::to_string(local_count_));
  Eigen::VectorXd x(static_cast<Eigen::Index>(size()));
  x[kMuscle] = p.macro.muscle;
  x[kWeight] = p.macro.weight;
  x[kHeight] = p.macro.height;
  x[kProportions] = p.macro.proportions;
  for (std::size_t j = 0; j < local_count_; ++j) x[static_cast<Eigen::Index>(kMacroCount + j)] = p.local[j];
  return x;
}

}  // namespace mnk::fit
