// The spectrum C API against the C++ core it wraps.
#include <gtest/gtest.h>

#include <vector>

#include "manikin/manikin.h"
#include "spectrum/spectrum.h"
#include "support/test_data.h"

namespace {

mnk_mesh* make_mesh(const mnk::TriMesh& m) {
  mnk_mesh* mesh = nullptr;
  EXPECT_EQ(mnk_mesh_new(&mesh, m.V.data(), m.V.rows(), m.F.data(), m.F.rows()), MNK_OK);
  return mesh;
}

TEST(SpectrumCapi, FillsTheCallerBufferAsTheCoreComputes) {
  const mnk::TriMesh torus = mnk::test::torus(24, 12, 2.0, 0.6);
  mnk_mesh* mesh = make_mesh(torus);
  mnk_spectrum_options o;
  ASSERT_EQ(mnk_spectrum_options_init(&o, MNK_SPECTRUM_OPTIONS_VERSION), MNK_OK);
  EXPECT_EQ(o.k, 500u);
  o.k = 30;
  o.kind = MNK_SPECTRUM_LAPLACE_BELTRAMI;
  size_t needed = 0;
  EXPECT_EQ(mnk_mesh_spectrum(mesh, &o, nullptr, 0, &needed), MNK_EBUFS);
  EXPECT_EQ(needed, 30u);
  std::vector<double> buf(30);
  ASSERT_EQ(mnk_mesh_spectrum(mesh, &o, buf.data(), buf.size(), &needed), MNK_OK) << mnk_error_last()->message;
  mnk::spectrum::SpectrumOptions so;
  so.kind = mnk::spectrum::Kind::LaplaceBeltrami;
  so.k = 30;
  const Eigen::VectorXd ref = mnk::spectrum::compute_spectrum(torus, so).descriptor;
  for (int i = 0; i < 30; ++i) EXPECT_NEAR(buf[i], ref[i], 1e-10 * ref[29]);

  o.raw = 1;
  EXPECT_EQ(mnk_mesh_spectrum(mesh, &o, buf.data(), buf.size(), &needed), MNK_EBUFS);
  EXPECT_EQ(needed, 32u);
  buf.resize(32);
  ASSERT_EQ(mnk_mesh_spectrum(mesh, &o, buf.data(), buf.size(), &needed), MNK_OK);
  EXPECT_NEAR(buf[0], 0.0, 1e-9);
  EXPECT_NEAR(buf[2] / buf[1], ref[0], 1e-10 * ref[0]);
  mnk_mesh_free(mesh);
}

TEST(SpectrumCapi, DefaultsAndErrors) {
  mnk_mesh* small = make_mesh(mnk::test::icosphere(1));  // 42 vertices
  std::vector<double> buf(600);
  size_t needed = 0;
  // Defaults ask for k = 500, more than 42 vertices carry.
  EXPECT_EQ(mnk_mesh_spectrum(small, nullptr, buf.data(), buf.size(), &needed), MNK_ERANGE);
  EXPECT_EQ(mnk_error_last()->code, MNK_ERANGE);
  mnk_spectrum_options o = MNK_SPECTRUM_OPTIONS_INIT;
  o.k = 10;
  o.slice_size = 0;  // the single-shift reference solve
  EXPECT_EQ(mnk_mesh_spectrum(small, &o, buf.data(), buf.size(), &needed), MNK_OK);
  EXPECT_EQ(needed, 10u);
  EXPECT_EQ(mnk_mesh_spectrum(nullptr, &o, buf.data(), buf.size(), &needed), MNK_EINVAL);
  o.kind = 7;
  EXPECT_EQ(mnk_mesh_spectrum(small, &o, buf.data(), buf.size(), &needed), MNK_EINVAL);
  o = mnk_spectrum_options MNK_SPECTRUM_OPTIONS_INIT;
  o.slice_size = 3;
  EXPECT_EQ(mnk_mesh_spectrum(small, &o, buf.data(), buf.size(), &needed), MNK_EINVAL);
  o = mnk_spectrum_options MNK_SPECTRUM_OPTIONS_INIT;
  o.tol = -1;
  EXPECT_EQ(mnk_mesh_spectrum(small, &o, buf.data(), buf.size(), &needed), MNK_EINVAL);
  o = mnk_spectrum_options MNK_SPECTRUM_OPTIONS_INIT;
  o.version = 99;
  EXPECT_EQ(mnk_mesh_spectrum(small, &o, buf.data(), buf.size(), &needed), MNK_EVERSION);
  EXPECT_EQ(mnk_spectrum_options_init(&o, 99), MNK_EVERSION);
  EXPECT_EQ(mnk_spectrum_options_init(nullptr, 1), MNK_EINVAL);
  mnk_mesh_free(small);
}

}  // namespace
