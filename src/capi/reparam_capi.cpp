// C API of the body-size reparameterization (include/manikin/reparam.h).
#include <climits>
#include <memory>
#include <string>

#include "capi/guard.h"
#include "capi/manifold_handles.h"
#include "manikin/reparam.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

mnk_reparam_options checked_options(const mnk_reparam_options* opts) {
  mnk_reparam_options o = MNK_REPARAM_OPTIONS_INIT;
  if (opts) {
    mnk::capi::check_struct_version(opts->version, MNK_REPARAM_OPTIONS_VERSION, "mnk_reparam_options");
    o = *opts;
  }
  if (o.kernel != MNK_RBF_AUTO) mnk::reparam::kernel_from_int(o.kernel);  // throws on a bad code
  return o;
}

// Fits with a fixed kernel, or sweeps and fits the LOOCV choice.
std::unique_ptr<mnk_reparam> fit(mnk::reparam::RbfProblem problem, const mnk_reparam_options& o) {
  auto h = std::make_unique<mnk_reparam>();
  if (o.kernel == MNK_RBF_AUTO) {
    mnk::reparam::SweepOptions so;
    so.sigma_min = o.sigma_min;
    so.sigma_max = o.sigma_max;
    so.per_decade = o.per_decade;
    so.condition_limit = o.condition_limit;
    h->sweep = mnk::reparam::sweep_kernels(problem, so);
    const mnk::reparam::SweepRow& best = h->sweep.rows[static_cast<std::size_t>(h->sweep.best)];
    h->map = mnk::reparam::PiecewiseRbf::fit(std::move(problem), best.kernel, best.sigma, o.condition_limit);
  } else {
    h->map = mnk::reparam::PiecewiseRbf::fit(std::move(problem), mnk::reparam::kernel_from_int(o.kernel), o.sigma,
                                             o.condition_limit);
  }
  h->sweep.condition_limit = o.condition_limit;
  return h;
}

const mnk_reparam& of(const mnk_reparam* r) { return *require(r, "reparam"); }

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_reparam_options, MNK_REPARAM_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_reparam_report, MNK_REPARAM_REPORT, report)

int mnk_reparam_fit(mnk_reparam** out, const mnk_manifold* manifold, const double* body_sizes, size_t n_samples,
                    size_t n_items, const mnk_reparam_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    const auto& sm = require(manifold, "manifold")->manifold;
    if (n_samples != static_cast<size_t>(sm.sample_count()))
      throw mnk::InvalidInputError("got body sizes of " + std::to_string(n_samples) + " samples, the manifold has " +
                                   std::to_string(sm.sample_count()));
    const mnk_reparam_options o = checked_options(opts);
    const mnk::RowMatrix U = mnk::capi::rows_of(body_sizes, n_samples, n_items, "body_sizes");
    *out = fit(mnk::reparam::RbfProblem::make(U, sm.parameters(), sm.neighbors()), o).release();
  });
}

int mnk_reparam_fit_local(mnk_reparam** out, const double* body_sizes, size_t n_samples, size_t n_items,
                          const double* parameters, size_t m, const int32_t* local_spaces, size_t k,
                          const mnk_reparam_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    const mnk_reparam_options o = checked_options(opts);
    const mnk::RowMatrix U = mnk::capi::rows_of(body_sizes, n_samples, n_items, "body_sizes");
    const mnk::RowMatrix S = mnk::capi::rows_of(parameters, n_samples, m, "parameters");
    require(local_spaces, "local_spaces");
    if (k < 2 || k > INT_MAX) throw mnk::InvalidInputError("local spaces need 2 <= k <= INT_MAX samples, got " + std::to_string(k));
    const mnk::IndexMatrix nb =
        Eigen::Map<const mnk::IndexMatrix>(local_spaces, static_cast<Eigen::Index>(n_samples), static_cast<Eigen::Index>(k));
    *out = fit(mnk::reparam::RbfProblem::make(U, S, nb), o).release();
  });
}

void mnk_reparam_free(mnk_reparam* reparam) { delete reparam; }

int mnk_reparam_evaluate(const mnk_reparam* reparam, const double* body_sizes, size_t n_items, double* buffer,
                         size_t capacity, size_t* needed, int32_t* local_space) {
  return guard(__func__, [&] {
    const auto& map = of(reparam).map;
    require(body_sizes, "body_sizes");
    if (n_items != static_cast<size_t>(map.item_count()))
      throw mnk::InvalidInputError("got " + std::to_string(n_items) + " body sizes, the map was fitted with " +
                                   std::to_string(map.item_count()));
    int space = -1;
    const Eigen::VectorXd s =
        map.evaluate(Eigen::Map<const Eigen::VectorXd>(body_sizes, static_cast<Eigen::Index>(n_items)), &space);
    mnk::capi::copy_out(__func__, s.data(), static_cast<size_t>(s.size()), buffer, capacity, needed);
    if (local_space) *local_space = space;
  });
}

int mnk_reparam_get_report(const mnk_reparam* reparam, mnk_reparam_report* report) {
  return guard(__func__, [&] {
    const mnk_reparam& r = of(reparam);
    require(report, "report");
    mnk::capi::check_struct_version(report->version, MNK_REPARAM_REPORT_VERSION, "mnk_reparam_report");
    report->kernel = static_cast<int32_t>(r.map.kernel());
    report->sigma = r.map.sigma();
    report->mean_loocv = r.map.mean_loocv();
    report->max_condition = r.map.max_condition();
    report->condition_limit = r.sweep.condition_limit;
    report->sweep_rows = r.sweep.rows.size();
  });
}

int mnk_reparam_sweep(const mnk_reparam* reparam, mnk_reparam_sweep_row* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const mnk::reparam::SweepResult& sw = of(reparam).sweep;
    std::vector<mnk_reparam_sweep_row> rows;
    for (std::size_t a = 0; a < sw.rows.size(); ++a) {
      const mnk::reparam::SweepRow& r = sw.rows[a];
      rows.push_back({static_cast<int32_t>(r.kernel), static_cast<uint32_t>(r.ill_conditioned),
                      static_cast<uint32_t>(r.spaces), static_cast<int>(a) == sw.best ? 1u : 0u, r.sigma,
                      r.mean_loocv, r.median_loocv, r.median_condition, r.max_condition});
    }
    mnk::capi::copy_out(__func__, rows.data(), rows.size(), buffer, capacity, needed);
  });
}

int mnk_reparam_write_sweep_csv(const mnk_reparam* reparam, const char* path) {
  return guard(__func__, [&] {
    const mnk::reparam::SweepResult& sw = of(reparam).sweep;
    require(path, "path");
    if (sw.rows.empty()) throw mnk::NotFoundError("this map was fitted with a fixed kernel: there is no sweep to write");
    mnk::reparam::write_sweep_csv(sw, path);
  });
}

}  // extern "C"
