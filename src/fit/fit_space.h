// The coefficients a fit varies, as one vector x: the macro sliders muscle, weight, height,
// proportions (in [0, 1]) followed by every local slider of the body model (in [-1, 1]).
// Gender, age and ethnic mix are not fitted: they come from the subject.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "makehuman/body_model.h"

namespace mnk::fit {

// What is known of a subject before fitting.
struct SubjectFacts {
  bool male = false;
  double age_years = 25;
  int dod_race = 0;  // ANSUR II DODRace code; 0 = unknown
};

// The ethnic mix we give a DODRace code (our choice; ANSUR II records self-reported race,
// MakeHuman blends three artist-made ethnic shapes): 1 White -> caucasian, 2 Black -> african,
// 4 Asian and 6 Pacific Islander -> asian, anything else (Hispanic, Native American, other,
// unknown) -> equal thirds.
void ethnic_mix_for_race(int dod_race, makehuman::MacroParams& m);

class FitSpace {
 public:
  static constexpr int kMuscle = 0, kWeight = 1, kHeight = 2, kProportions = 3, kMacroCount = 4;

  explicit FitSpace(std::size_t local_count);

  std::size_t size() const { return kMacroCount + local_count_; }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  // x of the neutral body: macro sliders 0.5, local sliders 0.
  Eigen::VectorXd neutral() const;
  // Clamps x into the bounds.
  Eigen::VectorXd project(const Eigen::VectorXd& x) const;

  // The body parameters of subject `facts` at x (gender 0/1, age slider from the years,
  // ethnic mix from the race code). RangeError when x has the wrong size.
  makehuman::BodyParams params(const SubjectFacts& facts, const Eigen::VectorXd& x) const;
  Eigen::VectorXd x_of(const makehuman::BodyParams& p) const;

 private:
  std::size_t local_count_;
  Eigen::VectorXd lower_, upper_;
};

}  // namespace mnk::fit
