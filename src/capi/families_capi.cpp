// C API of percentile manikins, boundary families and population samples
// (include/manikin/families.h).
#include <cmath>
#include <string>
#include <vector>

#include "capi/guard.h"
#include "capi/model_handles.h"
#include "families/boundary.h"
#include "families/size_gaussian.h"
#include "manikin/families.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

const mnk::model::GenderModel& gender_model(const mnk_model* model, int gender) {
  return mnk::capi::shape_of(model).gender(mnk::capi::to_gender(gender));
}

mnk::families::Gaussian size_gaussian(const mnk::model::GenderModel& gm) {
  if (!gm.completion) throw mnk::InvalidInputError("the model holds no size statistics for this gender");
  return {gm.completion->mean(), gm.completion->covariance()};
}

int item_index(const mnk::model::ShapeModel& m, const char* id) {
  require(id, "item id");
  const int k = m.size_index(id);
  if (k < 0) throw mnk::NotFoundError(std::string("the model has no size item '") + id + "'");
  return k;
}

}  // namespace

extern "C" {

int mnk_model_size_gaussian(const mnk_model* model, int gender, double* mean, size_t mean_capacity,
                            double* covariance, size_t covariance_capacity, size_t* p) {
  return guard(__func__, [&] {
    const mnk::families::Gaussian g = size_gaussian(gender_model(model, gender));
    const auto n = static_cast<size_t>(g.mean.size());
    if (p) *p = n;
    if (mean || mean_capacity) mnk::capi::copy_out(__func__, g.mean.data(), n, mean, mean_capacity, nullptr);
    if (covariance || covariance_capacity) {
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> c = g.cov;
      mnk::capi::copy_out(__func__, c.data(), n * n, covariance, covariance_capacity, nullptr);
    }
  });
}

int mnk_percentile_value(const mnk_model* model, int gender, const char* id, double percent, double* value) {
  return guard(__func__, [&] {
    require(value, "value");
    const auto& m = mnk::capi::shape_of(model);
    const mnk::families::Gaussian g = size_gaussian(gender_model(model, gender));
    const int k = item_index(m, id);
    *value = mnk::families::percentile_value(g.mean[k], std::sqrt(g.cov(k, k)), percent);
  });
}

MNK_CAPI_DEFINE_INIT(mnk_boundary_options, MNK_BOUNDARY_OPTIONS, opts)

int mnk_boundary_family(const mnk_model* model, const mnk_boundary_options* opts, double* points, size_t capacity,
                        size_t* needed, double* radius) {
  return guard(__func__, [&] {
    require(opts, "opts");
    mnk::capi::check_struct_version(opts->version, MNK_BOUNDARY_OPTIONS_VERSION, "mnk_boundary_options");
    const auto& m = mnk::capi::shape_of(model);
    if (opts->item_count > 0) require(opts->items, "opts->items");
    std::vector<int> key;
    for (size_t i = 0; i < opts->item_count; ++i) key.push_back(item_index(m, opts->items[i]));
    // The model's sample people of the gender (the people its size Gaussian is fitted to): the
    // ellipsoid's radius is calibrated on them rather than taken from the chi-square law.
    const auto& gm = gender_model(model, opts->gender);
    size_gaussian(gm);  // the model holds size statistics for the gender
    const mnk::families::BoundaryFamily f = mnk::families::boundary_family_of_people(
        Eigen::MatrixXd(gm.sizes), key, opts->accommodation, opts->diagonals != 0);
    std::vector<double> flat;
    for (const auto& p : f.points) flat.insert(flat.end(), p.values.data(), p.values.data() + p.values.size());
    if (radius) *radius = f.radius;
    mnk::capi::copy_out(__func__, flat.data(), flat.size(), points, capacity, needed);
  });
}

MNK_CAPI_DEFINE_INIT(mnk_sample_options, MNK_SAMPLE_OPTIONS, opts)

int mnk_sample_sizes(const mnk_model* model, const mnk_sample_options* opts, double* sizes, size_t capacity,
                     size_t* needed, size_t* rejected) {
  return guard(__func__, [&] {
    const mnk_sample_options o = mnk::capi::options_or_defaults(opts, MNK_SAMPLE_OPTIONS_VERSION, "mnk_sample_options",
                                                                mnk_sample_options MNK_SAMPLE_OPTIONS_INIT);
    const auto& m = mnk::capi::shape_of(model);
    const auto& gm = gender_model(model, o.gender);
    if (o.count < 1 || o.count > (size_t{1} << 26)) throw mnk::InvalidInputError("count must be in [1, 2^26]");
    mnk::families::Gaussian g = size_gaussian(gm);
    if (o.target_count > 0) require(o.targets, "opts->targets");
    std::vector<mnk::families::MarginalTarget> targets;
    for (size_t i = 0; i < o.target_count; ++i)
      targets.push_back({item_index(m, o.targets[i].id), o.targets[i].mean, o.targets[i].sd});
    g = mnk::families::with_marginals(g, targets);
    if (o.given_count > 0) require(o.given, "opts->given");
    std::vector<int> given;
    Eigen::VectorXd values(static_cast<Eigen::Index>(o.given_count));
    for (size_t i = 0; i < o.given_count; ++i) {
      given.push_back(item_index(m, o.given[i].id));
      values[static_cast<Eigen::Index>(i)] = o.given[i].value;
    }
    g = mnk::families::condition(g, given, values);
    const size_t p = static_cast<size_t>(g.mean.size());
    if (needed) *needed = o.count * p;
    if (!sizes || capacity < o.count * p) {
      mnk::capi::copy_out<double>(__func__, nullptr, o.count * p, sizes, capacity, needed);
      return;
    }
    // Given items sit exactly on their values, which may be anywhere inside their range.
    if (!(o.extrapolation >= 0 && o.extrapolation <= 0.5))
      throw mnk::InvalidInputError("extrapolation must be in [0, 0.5]");
    const Eigen::VectorXd width = gm.size_max - gm.size_min;
    Eigen::VectorXd lo = gm.size_min - o.extrapolation * width, hi = gm.size_max + o.extrapolation * width;
    for (size_t i = 0; i < given.size(); ++i) {
      lo[given[i]] = std::min(lo[given[i]], values[static_cast<Eigen::Index>(i)]);
      hi[given[i]] = std::max(hi[given[i]], values[static_cast<Eigen::Index>(i)]);
    }
    std::size_t redrawn = 0;
    const int age = m.size_index("age");
    const bool pooled_age = age >= 0 && given.empty() && targets.empty() && gm.sizes.rows() > 1;
    const Eigen::VectorXd* plo = o.within_range ? &lo : nullptr;
    const Eigen::VectorXd* phi = o.within_range ? &hi : nullptr;
    const Eigen::MatrixXd X =
        pooled_age ? mnk::families::draw_with_pool(g, age, gm.sizes.col(age), o.count, o.seed, plo, phi, &redrawn)
                   : mnk::families::draw(g, o.count, o.seed, plo, phi, &redrawn);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> R = X;
    for (size_t i = 0; i < given.size(); ++i) R.col(given[i]).setConstant(values[static_cast<Eigen::Index>(i)]);  // exactly
    std::copy(R.data(), R.data() + R.size(), sizes);
    if (rejected) *rejected = redrawn;
  });
}

}  // extern "C"
