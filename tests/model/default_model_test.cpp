// The committed default model (models/default.mnk) must be what the current code builds from
// ../shared: the same format version, builder revision, build options and shared-data
// fingerprint. When one of these changes, rebuild it with scripts/build-default-model.sh.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "model/input_digest.h"
#include "model/model_build.h"
#include "model/model_file.h"
#include "model/model_format.h"
#include "model/model_store.h"
#include "support/test_data.h"

namespace mnk::model {
namespace {

const std::string kPath = std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
const char* kRebuild = "; rebuild it with scripts/build-default-model.sh";

std::map<std::string, std::string> provenance(const ModelFile& f) {
  const auto list = load_shape_model(f)->provenance;
  return {list.begin(), list.end()};
}

TEST(DefaultModel, IsCommittedAndSmallEnough) {
  ASSERT_TRUE(std::filesystem::exists(kPath)) << kPath << " is missing" << kRebuild;
  EXPECT_LE(std::filesystem::file_size(kPath), 50u * 1024 * 1024);
}

TEST(DefaultModel, MatchesWhatTheCurrentCodeBuilds) {
  if (!std::filesystem::exists(kPath)) GTEST_SKIP() << "no default model (see IsCommittedAndSmallEnough)";
  const ModelFile f = ModelFile::open(kPath);
  EXPECT_EQ(f.major_version(), kFormatMajor) << kRebuild;
  EXPECT_EQ(f.minor_version(), kFormatMinor) << kRebuild;
  const auto p = provenance(f);
  EXPECT_EQ(p.at("build.revision"), std::to_string(kBuilderRevision)) << kRebuild;
  EXPECT_EQ(p.at("build.options"), build_options_text(BuildOptions{})) << kRebuild;
  ASSERT_TRUE(p.count("inputs.shared_digest")) << kRebuild;
  EXPECT_EQ(p.at("inputs.shared_digest"), shared_inputs_digest(test::shared_dir()))
      << "../shared differs from the data the default model was built from" << kRebuild;
}

TEST(DefaultModel, OpensWithBothGendersAndEveryItem) {
  if (!std::filesystem::exists(kPath)) GTEST_SKIP() << "no default model (see IsCommittedAndSmallEnough)";
  const auto m = load_shape_model(ModelFile::open(kPath));
  EXPECT_EQ(m->size_items.size(), 28u);  // age + 27 measured items
  for (const auto& gm : m->genders) EXPECT_GE(gm.samples.size(), 1000u);
}

}  // namespace
}  // namespace mnk::model
