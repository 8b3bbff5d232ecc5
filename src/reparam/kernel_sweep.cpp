#include "reparam/kernel_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "io/atomic_file.h"

namespace mnk::reparam {

namespace {

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

std::vector<double> sigma_grid(double sigma_min, double sigma_max, int per_decade) {
  if (!(sigma_min > 0.0) || !(sigma_max >= sigma_min) || !std::isfinite(sigma_max) || per_decade < 1)
    throw InvalidInputError("sigma grid needs 0 < sigma_min <= sigma_max and per_decade >= 1");
  const double decades = std::log10(sigma_max / sigma_min);
  const int steps = static_cast<int>(std::floor(decades * per_decade + 1e-9));
  std::vector<double> grid;
  for (int j = 0; j <= steps; ++j) grid.push_back(sigma_min * std::pow(10.0, static_cast<double>(j) / per_decade));
  return grid;
}

SweepResult sweep_kernels(const RbfProblem& problem, const SweepOptions& o, const std::vector<int>& spaces_in) {
  const int N = static_cast<int>(problem.Z.rows());
  std::vector<int> spaces = spaces_in;
  if (spaces.empty()) {
    spaces.resize(static_cast<std::size_t>(N));
    std::iota(spaces.begin(), spaces.end(), 0);
  }
  for (int i : spaces)
    if (i < 0 || i >= N) throw InvalidInputError("local space " + std::to_string(i) + " is out of range");
  if (o.kernels.empty()) throw InvalidInputError("no kernels to sweep");
  const std::vector<double> grid = sigma_grid(o.sigma_min, o.sigma_max, o.per_decade);

  // Distances and right-hand sides do not depend on the kernel: compute them once.
  std::vector<Eigen::MatrixXd> R, F;
  for (int i : spaces) {
    R.push_back(problem.distances(i));
    F.push_back(problem.values(i));
  }
  SweepResult res;
  res.condition_limit = o.condition_limit;
  res.spaces = spaces;
  std::vector<double> loocv(spaces.size()), cond(spaces.size()), good;
  for (RbfKernel kernel : o.kernels)
    for (double sigma : grid) {
      SweepRow row{kernel, sigma, 0.0, 0.0, 0.0, 0.0, 0, static_cast<int>(spaces.size())};
      good.clear();
      for (std::size_t a = 0; a < spaces.size(); ++a) {
        const LocalRbfSolution sol = solve_local_rbf(rbf_matrix(R[a], kernel, sigma), F[a]);
        cond[a] = sol.condition;
        const bool ok = sol.condition <= o.condition_limit;
        loocv[a] = ok ? sol.loocv : std::numeric_limits<double>::quiet_NaN();
        if (ok) good.push_back(sol.loocv);
        else ++row.ill_conditioned;
      }
      row.mean_loocv = good.empty() ? std::numeric_limits<double>::quiet_NaN()
                                    : std::accumulate(good.begin(), good.end(), 0.0) / static_cast<double>(good.size());
      row.median_loocv = median(good);
      row.median_condition = median(cond);
      row.max_condition = *std::max_element(cond.begin(), cond.end());
      res.rows.push_back(row);
      if (o.keep_per_space) {
        res.loocv.push_back(loocv);
        res.condition.push_back(cond);
      }
    }
  for (std::size_t r = 0; r < res.rows.size(); ++r) {
    const SweepRow& row = res.rows[r];
    if (row.ill_conditioned == 0 && std::isfinite(row.mean_loocv) &&
        (res.best < 0 || row.mean_loocv < res.rows[static_cast<std::size_t>(res.best)].mean_loocv))
      res.best = static_cast<int>(r);
  }
  if (res.best < 0)
    throw SolverError("no kernel and sigma in [" + std::to_string(o.sigma_min) + ", " + std::to_string(o.sigma_max) +
                      "] keeps every local RBF matrix below condition " + std::to_string(o.condition_limit));
  return res;
}

void write_sweep_csv(const SweepResult& r, const std::string& path) {
  std::ostringstream out;
  out << "kernel,sigma,mean_loocv,median_loocv,median_condition,max_condition,ill_conditioned,spaces,chosen\n";
  for (std::size_t a = 0; a < r.rows.size(); ++a) {
    const SweepRow& row = r.rows[a];
    out << kernel_name(row.kernel) << ',' << number(row.sigma) << ',' << number(row.mean_loocv) << ','
        << number(row.median_loocv) << ',' << number(row.median_condition) << ',' << number(row.max_condition) << ','
        << row.ill_conditioned << ',' << row.spaces << ',' << (static_cast<int>(a) == r.best ? 1 : 0) << '\n';
  }
  io::write_file_atomically(path, out.str());
}

void write_sweep_per_space_csv(const SweepResult& r, const std::string& path) {
  if (r.loocv.size() != r.rows.size()) throw InvalidInputError("the sweep did not keep per-space numbers (keep_per_space)");
  std::ostringstream out;
  out << "kernel,sigma,space,loocv,condition\n";
  for (std::size_t a = 0; a < r.rows.size(); ++a)
    for (std::size_t b = 0; b < r.spaces.size(); ++b)
      out << kernel_name(r.rows[a].kernel) << ',' << number(r.rows[a].sigma) << ',' << r.spaces[b] << ','
          << number(r.loocv[a][b]) << ',' << number(r.condition[a][b]) << '\n';
  io::write_file_atomically(path, out.str());
}

}  // namespace mnk::reparam
