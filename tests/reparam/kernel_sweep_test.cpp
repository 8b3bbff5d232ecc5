#include "reparam/kernel_sweep.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "reparam/rbf_test_data.h"

namespace mnk::reparam {
namespace {

TEST(KernelSweep, GridSpansTheThesisRange) {
  const std::vector<double> g = sigma_grid(1e-2, 1e5, 10);
  ASSERT_EQ(g.size(), 71u);
  EXPECT_DOUBLE_EQ(g.front(), 1e-2);
  EXPECT_NEAR(g.back(), 1e5, 1e-6);
  EXPECT_THROW(sigma_grid(0.0, 1.0, 10), InvalidInputError);
}

TEST(KernelSweep, ChoosesTheWellConditionedMinimumAndWritesCsv) {
  const testdata::Data d = testdata::make(300, 20, 11);
  const RbfProblem problem = RbfProblem::make(d.U, d.S, d.neighbors);
  SweepOptions o;
  o.per_decade = 4;
  o.keep_per_space = true;
  const SweepResult r = sweep_kernels(problem, o);
  ASSERT_EQ(r.rows.size(), 6u * 29u);
  ASSERT_GE(r.best, 0);
  const SweepRow& best = r.rows[static_cast<std::size_t>(r.best)];
  EXPECT_EQ(best.ill_conditioned, 0);
  for (const SweepRow& row : r.rows)
    if (row.ill_conditioned == 0) EXPECT_GE(row.mean_loocv, best.mean_loocv);
  // Wide Gaussians approach a constant matrix: the sweep must see that.
  bool saw_ill = false;
  for (const SweepRow& row : r.rows) saw_ill |= row.kernel == RbfKernel::Gaussian && row.sigma > 1e3 && row.ill_conditioned > 0;
  EXPECT_TRUE(saw_ill);
  // The chosen setting fits, and its mean LOOCV matches the sweep's.
  const PiecewiseRbf f = PiecewiseRbf::fit(problem, best.kernel, best.sigma, o.condition_limit);
  EXPECT_NEAR(f.mean_loocv(), best.mean_loocv, 1e-9 * best.mean_loocv);

  const std::string path = ::testing::TempDir() + "/manikin_sweep.csv";
  write_sweep_csv(r, path);
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "kernel,sigma,mean_loocv,median_loocv,median_condition,max_condition,ill_conditioned,spaces,chosen");
  int lines = 0, chosen = 0;
  while (std::getline(in, line)) {
    ++lines;
    chosen += line.back() == '1';
  }
  EXPECT_EQ(lines, static_cast<int>(r.rows.size()));
  EXPECT_EQ(chosen, 1);
  const std::string per_space = ::testing::TempDir() + "/manikin_sweep_spaces.csv";
  write_sweep_per_space_csv(r, per_space);
  std::ifstream in2(per_space);
  int lines2 = -1;
  while (std::getline(in2, line)) ++lines2;
  EXPECT_EQ(lines2, static_cast<int>(r.rows.size()) * 300);
  std::remove(path.c_str());
  std::remove(per_space.c_str());
}

TEST(KernelSweep, FailsClearlyWhenNothingIsWellConditioned) {
  const testdata::Data d = testdata::make(100, 10, 12);
  SweepOptions o;
  o.sigma_min = 1e4;
  o.sigma_max = 1e5;
  o.kernels = {RbfKernel::Gaussian};
  EXPECT_THROW(sweep_kernels(RbfProblem::make(d.U, d.S, d.neighbors), o), SolverError);
}

}  // namespace
}  // namespace mnk::reparam
