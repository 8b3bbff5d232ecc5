#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "manikin/manikin.h"
#include "support/child_process.h"
#include "support/synthetic_manifolds.h"

namespace {

// Swiss roll as the shape space; the "body sizes" are its true coordinates in other units.
TEST(ReparamCapi, FitsAutomaticallyAndEvaluates) {
  const mnk::test::ManifoldSample roll = mnk::test::swiss_roll(400, 0.05, 2014);
  mnk_manifold_options mo = MNK_MANIFOLD_OPTIONS_INIT;
  mo.dimension = 2;
  mnk_manifold* m = nullptr;
  ASSERT_EQ(mnk_manifold_learn(&m, roll.X.data(), 400, 3, &mo), MNK_OK) << mnk_error_last()->message;
  mnk::RowMatrix U = roll.truth;
  U.col(0) *= 10.0;

  mnk_reparam_options ro;
  ASSERT_EQ(mnk_reparam_options_init(&ro, MNK_REPARAM_OPTIONS_VERSION), MNK_OK);
  ro.per_decade = 3;
  mnk_reparam* r = nullptr;
  ASSERT_EQ(mnk_reparam_fit(&r, m, U.data(), 400, 2, &ro), MNK_OK) << mnk_error_last()->message;
  mnk_reparam_report rep = MNK_REPARAM_REPORT_INIT;
  ASSERT_EQ(mnk_reparam_get_report(r, &rep), MNK_OK);
  EXPECT_GE(rep.kernel, 0);
  EXPECT_LE(rep.max_condition, rep.condition_limit);
  EXPECT_EQ(rep.sweep_rows, 6u * 22u);

  size_t needed = 0;
  EXPECT_EQ(mnk_reparam_sweep(r, nullptr, 0, &needed), MNK_EBUFS);
  std::vector<mnk_reparam_sweep_row> rows(needed);
  ASSERT_EQ(mnk_reparam_sweep(r, rows.data(), rows.size(), &needed), MNK_OK);
  int chosen = 0;
  for (const auto& row : rows)
    if (row.chosen) {
      ++chosen;
      EXPECT_EQ(row.kernel, rep.kernel);
      EXPECT_EQ(row.sigma, rep.sigma);
    }
  EXPECT_EQ(chosen, 1);

  std::vector<double> S(800);
  ASSERT_EQ(mnk_manifold_parameters(m, S.data(), S.size(), &needed), MNK_OK);
  double s[2];
  int32_t space = -1;
  ASSERT_EQ(mnk_reparam_evaluate(r, &U(7, 0), 2, s, 2, &needed, &space), MNK_OK);
  EXPECT_EQ(space, 7);
  EXPECT_EQ(s[0], S[14]);
  EXPECT_EQ(s[1], S[15]);
  EXPECT_EQ(mnk_reparam_evaluate(r, &U(7, 0), 3, s, 2, &needed, &space), MNK_EINVAL);

  const std::string path = ::testing::TempDir() + "/manikin_capi_sweep.csv";
  ASSERT_EQ(mnk_reparam_write_sweep_csv(r, path.c_str()), MNK_OK);
  std::ifstream in(path);
  std::string line;
  int lines = 0;
  while (std::getline(in, line)) ++lines;
  EXPECT_EQ(lines, 1 + 6 * 22);
  in.close();

  // The CSV is written whole: a disk that is full halfway (a file size limit below the CSV's
  // size, in a child) gives MNK_EIO naming the path and leaves the old file as it was, with no
  // temporary file beside it.
  std::ofstream(path, std::ios::trunc) << "an earlier sweep\n";
  const int status = mnk::test::in_child([&] {
    ::signal(SIGXFSZ, SIG_IGN);  // the write then fails with EFBIG instead of killing the child
    const rlimit lim{1024, 1024};
    if (::setrlimit(RLIMIT_FSIZE, &lim) != 0) return 97;
    const int rc = mnk_reparam_write_sweep_csv(r, path.c_str());
    const std::string why = mnk_error_last()->message;
    std::fprintf(stderr, "child: %s\n", why.c_str());
    const bool named = why.find(path) != std::string::npos && why.find("File too large") != std::string::npos;
    return rc == MNK_EIO && named ? 0 : 1;
  });
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
  std::ifstream old(path);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(old), {}), "an earlier sweep\n");
  for (const auto& e : std::filesystem::directory_iterator(::testing::TempDir()))
    EXPECT_EQ(e.path().filename().string().rfind("manikin_capi_sweep.csv.partial-", 0), std::string::npos) << e.path();
  // A folder that is a plain file: MNK_EIO naming the path.
  const std::string inside = path + "/sweep.csv";
  EXPECT_EQ(mnk_reparam_write_sweep_csv(r, inside.c_str()), MNK_EIO);
  EXPECT_NE(std::string(mnk_error_last()->message).find(inside), std::string::npos) << mnk_error_last()->message;
  std::remove(path.c_str());
  mnk_reparam_free(r);

  // A fixed, ill-conditioned setting is refused.
  ro.kernel = MNK_RBF_GAUSSIAN;
  ro.sigma = 1e4;
  EXPECT_EQ(mnk_reparam_fit(&r, m, U.data(), 400, 2, &ro), MNK_ESOLVER);
  EXPECT_EQ(r, nullptr);
  ro.sigma = 1.0;
  ASSERT_EQ(mnk_reparam_fit(&r, m, U.data(), 400, 2, &ro), MNK_OK) << mnk_error_last()->message;
  EXPECT_EQ(mnk_reparam_write_sweep_csv(r, path.c_str()), MNK_ENOTFOUND);
  mnk_reparam_free(r);
  ro.kernel = 17;
  EXPECT_EQ(mnk_reparam_fit(&r, m, U.data(), 400, 2, &ro), MNK_EINVAL);
  EXPECT_EQ(mnk_reparam_fit(&r, m, U.data(), 399, 2, nullptr), MNK_EINVAL);
  mnk_reparam_free(nullptr);
  mnk_manifold_free(m);
}

TEST(ReparamCapi, FitsFromExplicitLocalSpaces) {
  const double U[5 * 1] = {1, 2, 3, 4, 5.5};
  const double S[5 * 1] = {0.1, 0.4, 0.9, 1.6, 3.0};
  const int32_t nb[5 * 3] = {0, 1, 2, 1, 0, 2, 2, 1, 3, 3, 2, 4, 4, 3, 2};
  mnk_reparam_options o = MNK_REPARAM_OPTIONS_INIT;
  o.kernel = MNK_RBF_MULTIQUADRIC;
  o.sigma = 0.5;
  mnk_reparam* r = nullptr;
  ASSERT_EQ(mnk_reparam_fit_local(&r, U, 5, 1, S, 1, nb, 3, &o), MNK_OK) << mnk_error_last()->message;
  double s = 0;
  size_t needed = 0;
  const double u = 2.0;
  ASSERT_EQ(mnk_reparam_evaluate(r, &u, 1, &s, 1, &needed, nullptr), MNK_OK);
  EXPECT_EQ(s, 0.4);
  const double u2 = 2.4;
  int32_t space = -1;
  ASSERT_EQ(mnk_reparam_evaluate(r, &u2, 1, &s, 1, &needed, &space), MNK_OK);
  EXPECT_EQ(space, 1);
  EXPECT_GT(s, 0.4);
  EXPECT_LT(s, 0.9);
  mnk_reparam_free(r);
  const int32_t bad[5 * 3] = {1, 0, 2, 1, 0, 2, 2, 1, 3, 3, 2, 4, 4, 3, 2};
  EXPECT_EQ(mnk_reparam_fit_local(&r, U, 5, 1, S, 1, bad, 3, &o), MNK_EINVAL);
}

}  // namespace
