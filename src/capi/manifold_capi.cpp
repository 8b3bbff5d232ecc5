// C API of the shape manifold (include/manikin/manifold.h).
#include <climits>
#include <memory>
#include <string>

#include "capi/guard.h"
#include "capi/manifold_handles.h"
#include "manikin/manifold.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace mnk::capi {

RowMatrix rows_of(const double* data, size_t rows, size_t cols, const char* name) {
  require(data, name);
  if (rows == 0 || cols == 0 || rows > INT_MAX || cols > INT_MAX || rows > SIZE_MAX / sizeof(double) / cols)
    throw InvalidInputError(std::string(name) + " must be a non-empty array of at most INT_MAX rows and columns, got " +
                            std::to_string(rows) + " by " + std::to_string(cols));
  return Eigen::Map<const RowMatrix>(data, static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols));
}

}  // namespace mnk::capi

namespace {

mnk::manifold::ManifoldOptions to_options(const mnk_manifold_options* opts) {
  mnk_manifold_options o = MNK_MANIFOLD_OPTIONS_INIT;
  if (opts) {
    mnk::capi::check_struct_version(opts->version, MNK_MANIFOLD_OPTIONS_VERSION, "mnk_manifold_options");
    o = *opts;
  }
  if (o.centering != MNK_CENTERING_SAMPLE && o.centering != MNK_CENTERING_MEAN)
    throw mnk::InvalidInputError("centering " + std::to_string(o.centering) + " is not an mnk_manifold_centering");
  if (o.eigensolver < MNK_EIGENSOLVER_AUTO || o.eigensolver > MNK_EIGENSOLVER_LANCZOS)
    throw mnk::InvalidInputError("eigensolver " + std::to_string(o.eigensolver) + " is not an mnk_eigensolver");
  mnk::manifold::ManifoldOptions out;
  out.k = o.neighbors;
  out.m = o.dimension;
  out.explained_variance = o.explained_variance;
  out.centering = static_cast<mnk::manifold::Centering>(o.centering);
  out.precompute_F = o.precompute != 0;
  out.eigensolver = static_cast<mnk::manifold::Eigensolver>(o.eigensolver);
  return out;
}

Eigen::Map<const Eigen::VectorXd> vector_of(const double* data, size_t n, size_t expected, const char* name) {
  require(data, name);
  if (n != expected)
    throw mnk::InvalidInputError(std::string(name) + " has " + std::to_string(n) + " values, " + std::to_string(expected) +
                                 " expected");
  return Eigen::Map<const Eigen::VectorXd>(data, static_cast<Eigen::Index>(n));
}

const mnk::manifold::ShapeManifold& of(const mnk_manifold* m) { return require(m, "manifold")->manifold; }

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_manifold_options, MNK_MANIFOLD_OPTIONS, opts)

MNK_CAPI_DEFINE_INIT(mnk_manifold_info, MNK_MANIFOLD_INFO, info)

int mnk_manifold_learn(mnk_manifold** out, const double* samples, size_t n_samples, size_t dimension,
                       const mnk_manifold_options* opts) {
  return guard(__func__, [&] {
    require(out, "out");
    *out = nullptr;
    const mnk::manifold::ManifoldOptions o = to_options(opts);
    auto h = std::make_unique<mnk_manifold>(
        mnk_manifold{mnk::manifold::ShapeManifold::learn(mnk::capi::rows_of(samples, n_samples, dimension, "samples"), o)});
    *out = h.release();
  });
}

void mnk_manifold_free(mnk_manifold* manifold) { delete manifold; }

int mnk_manifold_get_info(const mnk_manifold* manifold, mnk_manifold_info* info) {
  return guard(__func__, [&] {
    const auto& m = of(manifold);
    require(info, "info");
    mnk::capi::check_struct_version(info->version, MNK_MANIFOLD_INFO_VERSION, "mnk_manifold_info");
    info->sample_count = static_cast<uint64_t>(m.sample_count());
    info->descriptor_dimension = static_cast<uint64_t>(m.descriptor_dimension());
    info->neighbors = static_cast<uint32_t>(m.neighbors_per_space());
    info->dimension = static_cast<uint32_t>(m.dimension());
    info->estimated_dimension = static_cast<uint32_t>(m.dimension_estimate().estimate);
    info->explained_variance = m.dimension_estimate().threshold;
    info->explained_at_dimension = m.dimension_estimate().mean_explained[m.dimension() - 1];
    info->smallest_eigenvalue = m.eigenvalues()[0];
    info->largest_eigenvalue = m.eigenvalues()[m.dimension() - 1];
    info->eigensolver = static_cast<int32_t>(m.eigensolver_used());
  });
}

int mnk_manifold_explained_variance(const mnk_manifold* manifold, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const Eigen::VectorXd& v = of(manifold).dimension_estimate().mean_explained;
    mnk::capi::copy_out(__func__, v.data(), static_cast<size_t>(v.size()), buffer, capacity, needed);
  });
}

int mnk_manifold_parameters(const mnk_manifold* manifold, double* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& S = of(manifold).parameters();
    mnk::capi::copy_out(__func__, S.data(), static_cast<size_t>(S.size()), buffer, capacity, needed);
  });
}

int mnk_manifold_neighbors(const mnk_manifold* manifold, int32_t* buffer, size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& nb = of(manifold).neighbors();
    mnk::capi::copy_out(__func__, nb.data(), static_cast<size_t>(nb.size()), buffer, capacity, needed);
  });
}

int mnk_manifold_reconstruct(const mnk_manifold* manifold, const double* parameter, size_t m, double* buffer,
                             size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& sm = of(manifold);
    const Eigen::VectorXd x = sm.reconstruct(vector_of(parameter, m, static_cast<size_t>(sm.dimension()), "parameter"));
    mnk::capi::copy_out(__func__, x.data(), static_cast<size_t>(x.size()), buffer, capacity, needed);
  });
}

int mnk_manifold_weights(const mnk_manifold* manifold, const double* parameter, size_t m, int32_t* indices,
                         double* weights, size_t capacity, size_t* needed, int32_t* local_space) {
  return guard(__func__, [&] {
    const auto& sm = of(manifold);
    const auto k = static_cast<size_t>(sm.neighbors_per_space());
    if (needed) *needed = k;
    if (!indices || !weights || capacity < k)
      throw mnk::Error(MNK_EBUFS, "the index and weight buffers hold " + std::to_string(indices && weights ? capacity : 0) +
                                      " elements, " + std::to_string(k) + " needed");
    const mnk::manifold::LocalWeights w = sm.weights(vector_of(parameter, m, static_cast<size_t>(sm.dimension()), "parameter"));
    for (size_t j = 0; j < k; ++j) {
      indices[j] = w.indices[j];
      weights[j] = w.weights[static_cast<Eigen::Index>(j)];
    }
    if (local_space) *local_space = w.local_space;
  });
}

int mnk_manifold_project(const mnk_manifold* manifold, const double* descriptor, size_t n, double* buffer,
                         size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    const auto& sm = of(manifold);
    const Eigen::VectorXd s =
        sm.project(vector_of(descriptor, n, static_cast<size_t>(sm.descriptor_dimension()), "descriptor"));
    mnk::capi::copy_out(__func__, s.data(), static_cast<size_t>(s.size()), buffer, capacity, needed);
  });
}

}  // extern "C"
