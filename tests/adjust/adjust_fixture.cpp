#include "adjust_fixture.h"

#include <cmath>

#include "io/ansur_table.h"
#include "measure/tape.h"
#include "population/ansur_items.h"
#include "support/test_data.h"

namespace mnk::test {

const AdjustFixture& adjust_fixture() {
  static const AdjustFixture f = [] {
    AdjustFixture x;
    x.tmpl = body::load_template(shared_dir());
    auto tape = std::make_shared<const measure::Tape>(x.tmpl.mesh.F, x.tmpl.mesh.V.rows(), x.tmpl.landmarks);
    auto measurer = std::make_shared<const adjust::TapeMeasurer>(tape, x.tmpl.mesh.V.rows());
    auto basis = std::make_shared<const adjust::DeformationBasis>(x.tmpl.mesh, x.tmpl.mirror, adjust::BasisOptions{});
    x.adjuster = std::make_shared<const adjust::Adjuster>(measurer, basis, x.tmpl.mesh);
    return x;
  }();
  return f;
}

const std::map<std::string, MeanSd>& ansur_female_stats() {
  static const std::map<std::string, MeanSd> stats = [] {
    const io::AnsurTable table = io::read_ansur(shared_dir() + "/data/ansur2");
    const auto& items = population::ansur_items();
    std::vector<double> sum(items.size(), 0), sum2(items.size(), 0);
    double n = 0;
    for (const auto& s : table.subjects) {
      if (s.male) continue;
      const auto v = population::ansur_item_values(table, s);
      for (std::size_t k = 0; k < items.size(); ++k) sum[k] += v[k], sum2[k] += v[k] * v[k];
      n += 1;
    }
    std::map<std::string, MeanSd> out;
    for (std::size_t k = 0; k < items.size(); ++k) {
      const double mean = sum[k] / n;
      out[items[k].id] = {mean, std::sqrt(std::max(0.0, sum2[k] / n - mean * mean))};
    }
    return out;
  }();
  return stats;
}

}  // namespace mnk::test
