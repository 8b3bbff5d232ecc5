// The C structs' INIT macros give the C++ core's defaults (the macros are literals in a C
// header, so they cannot refer to the core; this test keeps the two from drifting apart).
#include <cstdio>

#include "iic/decode.h"
#include "manikin/iic.h"
#include "manikin/model.h"
#include "manikin/spectrum.h"
#include "manikin/synth.h"
#include "model/model_build.h"
#include "spectrum/spectrum.h"
#include "synth/synthesizer.h"
#include "manikin/tetra.h"
#include "tetra/tetrahedralize.h"

namespace {

int failures = 0;

template <class A, class B>
void expect_equal(const char* what, A c_value, B core_value) {
  if (!(static_cast<double>(c_value) == static_cast<double>(core_value))) {
    std::fprintf(stderr, "%s: the C default is %g, the core's %g\n", what, static_cast<double>(c_value),
                 static_cast<double>(core_value));
    ++failures;
  }
}

}  // namespace

int main() {
  const mnk_model_build_options c = MNK_MODEL_BUILD_OPTIONS_INIT;
  const mnk::model::BuildOptions core;
  expect_equal("spectrum_k", c.spectrum_k, core.spectrum_k);
  expect_equal("neighbors", c.neighbors, core.neighbors);
  expect_equal("dimension", c.dimension, core.dimension);
  expect_equal("max_samples_per_gender", c.max_samples_per_gender, core.max_samples_per_gender);
  expect_equal("threads", c.threads, core.threads);

  const mnk_synth_request r = MNK_SYNTH_REQUEST_INIT;
  const mnk::synth::Request q;
  expect_equal("gender", r.gender, static_cast<int>(q.gender));
  expect_equal("completion", r.completion, static_cast<int>(q.completion));
  expect_equal("blend", r.blend, static_cast<int>(q.blend));
  expect_equal("extrapolation", r.extrapolation, q.extrapolation);
  expect_equal("refine_iterations", r.refine_iterations, q.refine_iterations);
  expect_equal("refine_tolerance", r.refine_tolerance, q.refine_tolerance);

  const mnk_iic_decode_options d = MNK_IIC_DECODE_OPTIONS_INIT;
  const mnk::iic::DecodeOptions o;
  expect_equal("orthonormalization", d.orthonormalization, static_cast<int>(o.orthonormalization));
  expect_equal("frame_solver", d.frame_solver, static_cast<int>(o.solver));
  expect_equal("cg_tolerance", d.cg_tolerance, o.gauged.tolerance);
  expect_equal("cg_max_iterations", d.cg_max_iterations, o.gauged.max_iterations);
  expect_equal("gauge_steps", d.gauge_steps, o.gauged.gauge_steps);
  expect_equal("direct_fallback", d.direct_fallback, o.direct_fallback ? 1 : 0);
  expect_equal("refine_max_iterations", d.refine_max_iterations, o.refine_max_iterations);
  expect_equal("refine_epsilon", d.refine_epsilon, o.refine_epsilon);
  expect_equal("refine_weight", d.refine_weight, o.refine_weight);

  const mnk_spectrum_options sp = MNK_SPECTRUM_OPTIONS_INIT;
  const mnk::spectrum::SpectrumOptions so;
  expect_equal("spectrum kind", sp.kind, static_cast<int>(so.kind));
  expect_equal("spectrum k", sp.k, so.k);
  expect_equal("slice_size", sp.slice_size, so.slice_size);
  expect_equal("spectrum tol", sp.tol, so.tol);

  const mnk_tetra_options tc = MNK_TETRA_OPTIONS_INIT;
  const mnk::tetra::TetgenOptions to;
  expect_equal("tetra quality", tc.quality, to.quality);
  expect_equal("tetra max_volume", tc.max_volume, to.max_volume);
  expect_equal("tetra keep_surface", tc.keep_surface, to.keep_surface ? 1 : 0);
  expect_equal("tetra timeout_seconds", tc.timeout_seconds, to.timeout_seconds);
  if (failures == 0) std::printf("C option defaults match the core's\n");
  return failures == 0 ? 0 : 1;
}
