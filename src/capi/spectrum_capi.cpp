// C API of shape spectra (include/manikin/spectrum.h).
#include <cmath>
#include <string>

#include "capi/guard.h"
#include "capi/handles.h"
#include "manikin/spectrum.h"
#include "spectrum/spectrum.h"

using mnk::capi::guard;
using mnk::capi::require;

namespace {

mnk::spectrum::SpectrumOptions to_options(const mnk_spectrum_options& o) {
  mnk::spectrum::SpectrumOptions s;
  if (o.kind != MNK_SPECTRUM_MDS && o.kind != MNK_SPECTRUM_LAPLACE_BELTRAMI)
    throw mnk::InvalidInputError("kind " + std::to_string(o.kind) + " is not an mnk_spectrum_kind");
  s.kind = o.kind == MNK_SPECTRUM_MDS ? mnk::spectrum::Kind::MDS : mnk::spectrum::Kind::LaplaceBeltrami;
  if (o.k < 1 || o.k > static_cast<uint32_t>(INT32_MAX - 3))
    throw mnk::InvalidInputError("k = " + std::to_string(o.k) + " must be at least 1");
  s.k = static_cast<int>(o.k);
  if (o.raw != 0 && o.raw != 1) throw mnk::InvalidInputError("raw must be 0 or 1");
  if (o.slice_size != 0 && (o.slice_size < 4 || o.slice_size > static_cast<uint32_t>(INT32_MAX)))
    throw mnk::InvalidInputError("slice_size must be 0 or at least 4, got " + std::to_string(o.slice_size));
  s.slicing = o.slice_size != 0;
  if (s.slicing) s.slice_size = static_cast<int>(o.slice_size);
  if (!(o.tol >= 0 && o.tol <= 1e-3))
    throw mnk::InvalidInputError("tol must lie in [0, 1e-3], got " + std::to_string(o.tol));
  s.tol = o.tol;
  return s;
}

}  // namespace

extern "C" {

MNK_CAPI_DEFINE_INIT(mnk_spectrum_options, MNK_SPECTRUM_OPTIONS, opts)

int mnk_mesh_spectrum(const mnk_mesh* mesh, const mnk_spectrum_options* opts, double* buffer,
                      size_t capacity, size_t* needed) {
  return guard(__func__, [&] {
    require(mesh, "mesh");
    const mnk_spectrum_options o = mnk::capi::options_or_defaults(opts, MNK_SPECTRUM_OPTIONS_VERSION,
                                                             "mnk_spectrum_options", mnk_spectrum_options MNK_SPECTRUM_OPTIONS_INIT);
    const mnk::spectrum::SpectrumOptions so = to_options(o);
    const std::size_t n = static_cast<std::size_t>(so.k) + (o.raw ? 2 : 0);
    if (!buffer || capacity < n) {  // size query or too small: answer before the expensive part
      mnk::capi::copy_out<double>(__func__, nullptr, n, buffer, capacity, needed);
      return;
    }
    const mnk::spectrum::Spectrum s = mnk::spectrum::compute_spectrum(mesh->mesh, so);
    const Eigen::VectorXd& v = o.raw ? s.eigenvalues : s.descriptor;
    mnk::capi::copy_out(__func__, v.data(), n, buffer, capacity, needed);
  });
}

}  // extern "C"
