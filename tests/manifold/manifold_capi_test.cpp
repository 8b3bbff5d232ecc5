#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "manikin/manikin.h"
#include "support/synthetic_manifolds.h"

namespace {

struct Learned {
  mnk_manifold* m = nullptr;
  mnk::RowMatrix X;
  ~Learned() { mnk_manifold_free(m); }
};

void learn(Learned& l, int N, const mnk_manifold_options* o) {
  l.X = mnk::test::swiss_roll(N, 0.05, 2014).X;
  ASSERT_EQ(mnk_manifold_learn(&l.m, l.X.data(), static_cast<size_t>(N), 3, o), MNK_OK) << mnk_error_last()->message;
}

TEST(ManifoldCapi, LearnQueryReconstructAndWeigh) {
  mnk_manifold_options o;
  ASSERT_EQ(mnk_manifold_options_init(&o, MNK_MANIFOLD_OPTIONS_VERSION), MNK_OK);
  EXPECT_EQ(o.neighbors, 8);
  Learned l;
  learn(l, 400, &o);  // m = 0: the estimate
  mnk_manifold_info info = MNK_MANIFOLD_INFO_INIT;
  ASSERT_EQ(mnk_manifold_get_info(l.m, &info), MNK_OK);
  EXPECT_EQ(info.sample_count, 400u);
  EXPECT_EQ(info.descriptor_dimension, 3u);
  EXPECT_EQ(info.estimated_dimension, 2u);
  EXPECT_EQ(info.dimension, 2u);
  EXPECT_LE(info.smallest_eigenvalue, info.largest_eigenvalue);

  size_t needed = 0;
  EXPECT_EQ(mnk_manifold_parameters(l.m, nullptr, 0, &needed), MNK_EBUFS);
  EXPECT_EQ(needed, 800u);
  std::vector<double> S(needed);
  ASSERT_EQ(mnk_manifold_parameters(l.m, S.data(), S.size(), &needed), MNK_OK);
  std::vector<int32_t> nb(400 * 8);
  ASSERT_EQ(mnk_manifold_neighbors(l.m, nb.data(), nb.size(), &needed), MNK_OK);
  EXPECT_EQ(nb[8 * 17], 17);
  std::vector<double> ev(8);
  ASSERT_EQ(mnk_manifold_explained_variance(l.m, ev.data(), ev.size(), &needed), MNK_OK);
  EXPECT_NEAR(ev[7], 1.0, 1e-12);

  double x[3];
  ASSERT_EQ(mnk_manifold_reconstruct(l.m, &S[2 * 33], 2, x, 3, &needed), MNK_OK);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], l.X(33, c), 1e-10);

  int32_t idx[8], space = -1;
  double w[8];
  const double s[2] = {0.5 * (S[0] + S[2 * nb[1]]), 0.5 * (S[1] + S[2 * nb[1] + 1])};
  EXPECT_EQ(mnk_manifold_weights(l.m, s, 2, idx, w, 4, &needed, &space), MNK_EBUFS);
  EXPECT_EQ(needed, 8u);
  ASSERT_EQ(mnk_manifold_weights(l.m, s, 2, idx, w, 8, &needed, &space), MNK_OK);
  ASSERT_EQ(mnk_manifold_reconstruct(l.m, s, 2, x, 3, &needed), MNK_OK);
  double sum = 0, y[3] = {0, 0, 0};
  for (int j = 0; j < 8; ++j) {
    sum += w[j];
    for (int c = 0; c < 3; ++c) y[c] += w[j] * l.X(idx[j], c);
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(y[c], x[c], 1e-10);
  EXPECT_EQ(idx[0], space);

  double p[2];
  ASSERT_EQ(mnk_manifold_project(l.m, &l.X(12, 0), 3, p, 2, &needed), MNK_OK);
  EXPECT_NEAR(p[0], S[24], 1e-10);
  EXPECT_NEAR(p[1], S[25], 1e-10);
}

TEST(ManifoldCapi, ReportsErrors) {
  mnk_manifold* m = nullptr;
  EXPECT_EQ(mnk_manifold_learn(&m, nullptr, 10, 3, nullptr), MNK_EINVAL);
  EXPECT_EQ(m, nullptr);
  mnk::RowMatrix X = mnk::test::swiss_roll(100, 0.05, 1).X;
  mnk_manifold_options o = MNK_MANIFOLD_OPTIONS_INIT;
  o.neighbors = 100;
  EXPECT_EQ(mnk_manifold_learn(&m, X.data(), 100, 3, &o), MNK_EINVAL);
  EXPECT_NE(std::string(mnk_error_last()->message).find("k = 100"), std::string::npos);
  o = MNK_MANIFOLD_OPTIONS_INIT;
  o.dimension = 8;
  EXPECT_EQ(mnk_manifold_learn(&m, X.data(), 100, 3, &o), MNK_EINVAL);
  o = MNK_MANIFOLD_OPTIONS_INIT;
  o.version = 99;
  EXPECT_EQ(mnk_manifold_learn(&m, X.data(), 100, 3, &o), MNK_EVERSION);
  X(5, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(mnk_manifold_learn(&m, X.data(), 100, 3, nullptr), MNK_EINVAL);
  X(5, 0) = X(6, 0);
  X(5, 1) = X(6, 1);
  X(5, 2) = X(6, 2);
  EXPECT_EQ(mnk_manifold_learn(&m, X.data(), 100, 3, nullptr), MNK_EINVAL);
  EXPECT_NE(std::string(mnk_error_last()->message).find("identical"), std::string::npos);
  mnk_manifold_free(nullptr);

  Learned l;
  mnk_manifold_options o2 = MNK_MANIFOLD_OPTIONS_INIT;
  o2.dimension = 2;
  learn(l, 400, &o2);
  double s[3] = {0, 0, 0}, x[3];
  size_t needed = 0;
  EXPECT_EQ(mnk_manifold_reconstruct(l.m, s, 3, x, 3, &needed), MNK_EINVAL);
  EXPECT_EQ(mnk_manifold_reconstruct(l.m, s, 2, x, 2, &needed), MNK_EBUFS) << mnk_error_last()->message;
  EXPECT_EQ(needed, 3u);
  EXPECT_EQ(mnk_manifold_reconstruct(nullptr, s, 2, x, 3, &needed), MNK_EINVAL);
}

}  // namespace
