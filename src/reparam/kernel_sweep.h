// The sigma sweep of thesis section 7.3 (the data of Figs. 7.2-7.3): for each kernel and each
// sigma of a log grid, every local space's RBF condition number and LOOCV error (Rippa), and
// the automatic choice of kernel and sigma by the smallest mean LOOCV error among the settings
// under which no local space is ill-conditioned.
#pragma once

#include <string>
#include <vector>

#include "reparam/piecewise_rbf.h"

namespace mnk::reparam {

struct SweepOptions {
  double sigma_min = 1e-2, sigma_max = 1e5;  // in standard deviations of the body-size items
  int per_decade = 10;                        // grid points per factor 10
  double condition_limit = kDefaultConditionLimit;
  std::vector<RbfKernel> kernels = {RbfKernel::Gaussian,         RbfKernel::Multiquadric,
                                    RbfKernel::InverseMultiquadric, RbfKernel::InverseQuadratic,
                                    RbfKernel::ThinPlate,        RbfKernel::Polyharmonic3};
  bool keep_per_space = false;  // keep every local space's numbers (kernels x sigmas x N pairs)
};

struct SweepRow {
  RbfKernel kernel;
  double sigma;
  double mean_loocv;        // over the well-conditioned local spaces (NaN if none)
  double median_loocv;
  double median_condition;
  double max_condition;
  int ill_conditioned;      // local spaces with condition > limit
  int spaces;
};

struct SweepResult {
  std::vector<SweepRow> rows;               // kernel-major, sigma ascending
  std::vector<std::vector<double>> loocv;   // per row, per local space (if kept)
  std::vector<std::vector<double>> condition;
  std::vector<int> spaces;                  // the local spaces swept
  int best = -1;                            // index into rows of the automatic choice
  double condition_limit = 0.0;
};

// sigma_min * 10^(j / per_decade) up to sigma_max (inclusive, up to rounding).
std::vector<double> sigma_grid(double sigma_min, double sigma_max, int per_decade);

// Sweeps `spaces` (all local spaces when empty). SolverError if no setting is well-conditioned
// everywhere.
SweepResult sweep_kernels(const RbfProblem& problem, const SweepOptions& options,
                          const std::vector<int>& spaces = {});

// The two CSVs are written whole (io/atomic_file.h): IoError naming `path` leaves what it held.
// CSV: kernel,sigma,mean_loocv,median_loocv,median_condition,max_condition,ill_conditioned,spaces,chosen
void write_sweep_csv(const SweepResult& result, const std::string& path);
// CSV of the kept per-space numbers: kernel,sigma,space,loocv,condition (InvalidInputError if
// they were not kept).
void write_sweep_per_space_csv(const SweepResult& result, const std::string& path);

}  // namespace mnk::reparam
