// The C API of the evaluation: option checks and a small OLS-only run that writes its files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "manikin/manikin.h"
#include "support/test_data.h"

namespace {

TEST(EvalCapi, OptionsInitAndChecks) {
  mnk_eval_options o;
  ASSERT_EQ(mnk_eval_options_init(&o, MNK_EVAL_OPTIONS_VERSION), MNK_OK);
  EXPECT_EQ(o.scenarios, MNK_EVAL_SCENARIOS_ALL);
  EXPECT_EQ(o.pca_rank, 40u);
  EXPECT_EQ(mnk_eval_options_init(&o, 99), MNK_EVERSION);
  EXPECT_EQ(mnk_eval_options_init(nullptr, MNK_EVAL_OPTIONS_VERSION), MNK_EINVAL);
  EXPECT_EQ(mnk_eval_run(nullptr, nullptr), MNK_EINVAL);
  EXPECT_EQ(mnk_eval_run(nullptr, &o), MNK_EINVAL);  // no ansur_dir
  EXPECT_NE(std::string(mnk_error_last()->message).find("ansur_dir"), std::string::npos);
  const std::string ansur = mnk::test::shared_dir() + "/data/ansur2";
  o.ansur_dir = ansur.c_str();
  o.out_dir = "/nonexistent-manikin-eval";
  o.scenarios = 0x10;
  EXPECT_EQ(mnk_eval_run(nullptr, &o), MNK_EINVAL);
  o.version = 7;
  EXPECT_EQ(mnk_eval_run(nullptr, &o), MNK_EVERSION);
  mnk_eval_options missing = MNK_EVAL_OPTIONS_INIT;
  missing.ansur_dir = "/nonexistent-ansur";
  missing.out_dir = "/tmp";
  EXPECT_EQ(mnk_eval_run(nullptr, &missing), MNK_EIO);
}

TEST(EvalCapi, OlsOnlyRunWritesTheFiles) {
  const std::string ansur = mnk::test::shared_dir() + "/data/ansur2";
  const auto dir = std::filesystem::temp_directory_path() / ("manikin_eval_capi_" + std::to_string(::getpid()));
  const std::string out = dir.string();
  mnk_eval_options o = MNK_EVAL_OPTIONS_INIT;
  o.ansur_dir = ansur.c_str();
  o.out_dir = out.c_str();
  o.subjects = 20;
  o.scenarios = MNK_EVAL_SCENARIO_B | MNK_EVAL_SCENARIO_D;
  mnk_eval_summary s{};
  ASSERT_EQ(mnk_eval_run(&s, &o), MNK_OK) << mnk_error_last()->message;
  EXPECT_EQ(s.subjects, 20u);
  EXPECT_EQ(s.methods, 1u);
  EXPECT_GT(s.rows, 25u);
  std::ifstream md(dir / "eval_summary.md");
  std::stringstream text;
  text << md.rdbuf();
  EXPECT_NE(text.str().find("## Scenario (b)"), std::string::npos);
  EXPECT_NE(text.str().find("## Scenario (d)"), std::string::npos);
  EXPECT_EQ(text.str().find("## Scenario (a)"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
