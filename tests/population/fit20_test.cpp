// The CI check of the fit with the real tape: 20 train subjects (10 women, 10 men, spread over
// the split) are fitted as the population build fits them, and each item's mean and maximum
// |body - ANSUR II| must stay within the bounds recorded in fit20_bounds.csv, which were
// measured by this test (MANIKIN_WRITE_FIT20_BOUNDS=path writes the measured values there)
// with 5% + 0.05 headroom for floating-point differences between builds.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "io/ansur_table.h"
#include "io/mesh_io.h"
#include "population/ansur_items.h"
#include "population/density.h"
#include "population/population_builder.h"
#include "population/tape_measure.h"
#include "support/test_data.h"

namespace mnk::population {
namespace {

std::vector<const io::AnsurSubject*> twenty_train_subjects(const io::AnsurTable& table,
                                                           const std::unordered_map<int64_t, io::Split>& split) {
  std::vector<const io::AnsurSubject*> by_gender[2];
  for (const auto& s : table.subjects)
    if (split.at(s.id) == io::Split::Train) by_gender[s.male].push_back(&s);
  std::vector<const io::AnsurSubject*> out;
  for (const auto& g : by_gender)
    for (std::size_t k = 0; k < 10; ++k) out.push_back(g[k * g.size() / 10]);
  return out;
}

TEST(Fit20, PerItemErrorsStayWithinTheRecordedBounds) {
  const std::string shared = test::shared_dir();
  const makehuman::BodyModel model(shared + "/data/makehuman-hm08", makehuman::fitting_modifiers());
  const TapeMeasure tape_female(shared, kDefaultDensityFemale), tape_male(shared, kDefaultDensityMale);
  const fit::BodyFitter fitter_female(model, tape_female, ansur_fit_items(), default_fit_options());
  const fit::BodyFitter fitter_male(model, tape_male, ansur_fit_items(), default_fit_options());
  const auto table = io::read_ansur(shared + "/data/ansur2");
  const auto split = io::read_split(shared + "/data/ansur2/split.csv");
  const auto& items = ansur_items();
  std::vector<double> mean(items.size(), 0.0), max(items.size(), 0.0);
  const auto subjects = twenty_train_subjects(table, split);
  for (const auto* s : subjects) {
    const auto v = ansur_item_values(table, *s);
    const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
    const auto r = (s->male ? fitter_male : fitter_female).fit({s->male, s->age_years, s->dod_race}, y);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const double e = std::abs(r.measured[static_cast<Eigen::Index>(i)] - y[static_cast<Eigen::Index>(i)]);
      mean[i] += e / static_cast<double>(subjects.size());
      max[i] = std::max(max[i], e);
    }
  }
  if (const char* out = std::getenv("MANIKIN_WRITE_FIT20_BOUNDS"); out && *out) {
    std::ostringstream csv;
    csv << "# measured by tests/population/fit20_test.cpp: item, mean |body - ANSUR II|, max, over 20 train subjects\n";
    csv << "item,mean_abs,max_abs\n";
    for (std::size_t i = 0; i < items.size(); ++i) csv << items[i].id << "," << mean[i] << "," << max[i] << "\n";
    io::write_file_bytes(out, csv.str());
  }
  std::map<std::string, std::pair<double, double>> bounds;
  std::ifstream in(std::string(MANIKIN_FIT20_BOUNDS));
  ASSERT_TRUE(in) << "cannot read " << MANIKIN_FIT20_BOUNDS;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("item,", 0) == 0) continue;
    std::istringstream ls(line);
    std::string id, a, b;
    std::getline(ls, id, ',');
    std::getline(ls, a, ',');
    std::getline(ls, b, ',');
    bounds[id] = {std::stod(a), std::stod(b)};
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    ASSERT_EQ(bounds.count(items[i].id), 1u) << items[i].id << " has no recorded bound";
    const auto [bm, bx] = bounds[items[i].id];
    EXPECT_LE(mean[i], bm * 1.05 + 0.05) << items[i].id << " mean |error|";
    EXPECT_LE(max[i], bx * 1.05 + 0.05) << items[i].id << " max |error|";
  }
}

}  // namespace
}  // namespace mnk::population
