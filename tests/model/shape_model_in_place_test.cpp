// The committed default model loads its large matrices in place (SharedMatrix views of the
// file's bytes): they point into the file's payloads, keep the bytes alive after the ModelFile
// is gone and release them with the model, and a damaged section still fails the load with the
// checksum error it always gave.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/model_store.h"

namespace {

using namespace mnk::model;

const std::string kPath = std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";

bool inside(const void* p, std::string_view payload) {
  const auto* c = static_cast<const char*>(p);
  return c >= payload.data() && c < payload.data() + payload.size();
}

TEST(ShapeModelInPlace, LargeMatricesAreTheFilesBytes) {
  const ModelFile file = ModelFile::open(kPath);
  const auto model = load_shape_model(file);
  for (const GenderModel& gm : model->genders) {
    const std::string g = gender_name(gm.gender);
    const auto ms = gm.manifold.state();
    const auto rs = gm.map.state();
    EXPECT_TRUE(inside(gm.sizes.data(), file.payload(g + ".sizes"))) << g;
    EXPECT_TRUE(inside(ms.S.data(), file.payload(g + ".manifold.parameters"))) << g;
    EXPECT_TRUE(inside(ms.neighbors.data(), file.payload(g + ".manifold.neighbors"))) << g;
    EXPECT_TRUE(inside(ms.G.data(), file.payload(g + ".manifold.G"))) << g;
    EXPECT_TRUE(inside(rs.W.data(), file.payload(g + ".rbf.W"))) << g;
    EXPECT_TRUE(inside(rs.problem.Z.data(), file.payload(g + ".rbf.Z"))) << g;
    // The map's parameters and local spaces are the manifold's, not copies.
    EXPECT_EQ(rs.problem.S.data(), ms.S.data()) << g;
    EXPECT_EQ(rs.problem.neighbors.data(), ms.neighbors.data()) << g;
    EXPECT_TRUE(ms.G == matrix_view<double>(file, g + ".manifold.G")) << g;
    EXPECT_TRUE(rs.W == matrix_view<double>(file, g + ".rbf.W")) << g;
  }
}

TEST(ShapeModelInPlace, TheModelKeepsTheBytesAfterTheFileAndReleasesThemWithIt) {
  std::weak_ptr<const void> bytes;
  std::shared_ptr<const ShapeModel> model;
  {
    const ModelFile file = ModelFile::open(kPath);
    bytes = file.retain_bytes();
    model = load_shape_model(file);
  }
  ASSERT_FALSE(bytes.expired());
  const ModelFile again = ModelFile::open(kPath);
  const GenderModel& gm = model->gender(Gender::Male);
  EXPECT_TRUE(gm.sizes == matrix_view<double>(again, "male.sizes"));
  EXPECT_TRUE(gm.map.state().W == matrix_view<double>(again, "male.rbf.W"));
  const Eigen::VectorXd s = gm.manifold.parameters().row(17).transpose();
  EXPECT_EQ(gm.manifold.weights_in(17, s).indices.front(), 17);
  EXPECT_EQ(gm.completion->item_count(), static_cast<Eigen::Index>(model->size_items.size()));
  model.reset();
  EXPECT_TRUE(bytes.expired());
}

TEST(ShapeModelInPlace, ADamagedSectionStillFailsTheLoadWithItsChecksumError) {
  const std::string good = mnk::io::read_file_bytes(kPath);
  const ModelFile layout = ModelFile::parse(FileBytes::copy_of(good.data(), good.size()), "layout");
  for (const char* name : {"female.manifold.G", "male.rbf.W", "female.sizes"}) {
    std::string bad = good;
    const SectionInfo& s = layout.section(name);
    bad[static_cast<std::size_t>(s.offset + s.size / 2)] ^= 0x10;
    // Verified at open: the open fails.
    EXPECT_THROW(ModelFile::parse(FileBytes::copy_of(bad.data(), bad.size()), "bad.mnk"), mnk::CorruptError) << name;
    // Verified on access: the load fails, with the message the section's payload gives.
    const ModelFile lazy = ModelFile::parse(FileBytes::copy_of(bad.data(), bad.size()), "bad.mnk", Verify::OnAccess);
    std::string expected;
    try {
      (void)ModelFile::parse(FileBytes::copy_of(bad.data(), bad.size()), "bad.mnk", Verify::OnAccess).payload(name);
    } catch (const mnk::CorruptError& e) {
      expected = e.what();
    }
    ASSERT_NE(expected.find(name), std::string::npos) << expected;
    try {
      (void)load_shape_model(lazy);
      ADD_FAILURE() << name << ": the load did not fail";
    } catch (const mnk::CorruptError& e) {
      EXPECT_EQ(std::string(e.what()), expected);
    }
  }
}

}  // namespace
