// One template, tape, deformation basis and adjuster for the adjustment tests (made once per
// test program: the basis and the Jacobian take about a second), and the ANSUR II female
// means and standard deviations of the tape's items.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "adjust/adjuster.h"
#include "body/template.h"

namespace mnk::test {

struct AdjustFixture {
  body::Template tmpl;
  std::shared_ptr<const adjust::Adjuster> adjuster;
};

const AdjustFixture& adjust_fixture();

struct MeanSd {
  double mean = 0, sd = 0;
};
// Per item id of population::ansur_items(): the female subjects' mean and standard deviation.
const std::map<std::string, MeanSd>& ansur_female_stats();

}  // namespace mnk::test
