// The model C API: open, queries, buffers, errors with their codes and messages.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "io/mesh_io.h"
#include "manikin/manikin.h"
#include "model/model_format.h"
#include "model/model_test_util.h"

namespace {

class ModelCapi : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = mnk::test::temp_path("c.mnk");
    mnk::test::small_model_writer().write(path_);
  }
  void TearDown() override { std::remove(path_.c_str()); }
  std::string path_;
};

std::string last_message() { return mnk_error_last()->message; }

TEST_F(ModelCapi, OpensAndAnswersQueries) {
  for (int load : {MNK_MODEL_LOAD_AUTO, MNK_MODEL_LOAD_MMAP, MNK_MODEL_LOAD_READ}) {
    for (int verify : {MNK_MODEL_VERIFY_ON_OPEN, MNK_MODEL_VERIFY_ON_ACCESS}) {
      mnk_model_options o;
      ASSERT_EQ(mnk_model_options_init(&o, MNK_MODEL_OPTIONS_VERSION), MNK_OK);
      o.load = load;
      o.verify = verify;
      mnk_model* m = nullptr;
      ASSERT_EQ(mnk_model_open(&m, path_.c_str(), &o), MNK_OK) << last_message();
      uint32_t major = 0, minor = 99;
      ASSERT_EQ(mnk_model_format_version(m, &major, &minor), MNK_OK);
      EXPECT_EQ(major, 1u);
      EXPECT_EQ(minor, 0u);
      EXPECT_EQ(mnk_model_verify(m), MNK_OK);
      ASSERT_EQ(mnk_model_section_count(m), 9u);
      char name[64];
      size_t needed = 0;
      ASSERT_EQ(mnk_model_section_name(m, 1, name, sizeof name, &needed), MNK_OK);
      EXPECT_STREQ(name, "template.faces");
      EXPECT_EQ(needed, sizeof "template.faces");
      mnk_model_section_info info = MNK_MODEL_SECTION_INFO_INIT;
      ASSERT_EQ(mnk_model_section_describe(m, 1, &info), MNK_OK);
      EXPECT_EQ(info.type, 6u);  // int32
      EXPECT_EQ(info.rank, 2u);
      EXPECT_EQ(info.dims[0], 80u);
      EXPECT_EQ(info.dims[1], 3u);
      EXPECT_EQ(info.size, 80u * 3u * 4u);
      EXPECT_EQ(info.offset % 64, 0u);
      mnk_model_free(m);
    }
  }
}

TEST_F(ModelCapi, ProvenanceAndBuffers) {
  mnk_model* m = nullptr;
  ASSERT_EQ(mnk_model_open(&m, path_.c_str(), nullptr), MNK_OK) << last_message();
  ASSERT_EQ(mnk_model_provenance_count(m), 3u);
  size_t needed = 0;
  EXPECT_EQ(mnk_model_provenance_key(m, 1, nullptr, 0, &needed), MNK_EBUFS);
  EXPECT_EQ(needed, sizeof "format.version");
  char small[4];
  EXPECT_EQ(mnk_model_provenance_key(m, 1, small, sizeof small, &needed), MNK_EBUFS);
  EXPECT_EQ(mnk_error_last()->code, MNK_EBUFS);
  char key[32];
  ASSERT_EQ(mnk_model_provenance_key(m, 1, key, sizeof key, nullptr), MNK_OK);
  EXPECT_STREQ(key, "format.version");
  char value[32];
  ASSERT_EQ(mnk_model_provenance_value(m, "build.k", value, sizeof value, &needed), MNK_OK);
  EXPECT_STREQ(value, "500");
  EXPECT_EQ(mnk_model_provenance_value(m, "build.x", value, sizeof value, &needed), MNK_ENOTFOUND);
  EXPECT_NE(last_message().find("no key 'build.x'"), std::string::npos) << last_message();
  EXPECT_EQ(mnk_model_provenance_key(m, 3, key, sizeof key, nullptr), MNK_EINVAL);
  EXPECT_EQ(mnk_model_section_name(m, 9, key, sizeof key, nullptr), MNK_EINVAL);
  mnk_model_free(m);
}

TEST_F(ModelCapi, ErrorsCarryTheirCodes) {
  mnk_model* m = reinterpret_cast<mnk_model*>(0x1);
  EXPECT_EQ(mnk_model_open(&m, "/nonexistent/x.mnk", nullptr), MNK_EIO);
  EXPECT_EQ(m, nullptr);
  EXPECT_EQ(mnk_model_open(nullptr, path_.c_str(), nullptr), MNK_EINVAL);
  EXPECT_EQ(mnk_model_open(&m, nullptr, nullptr), MNK_EINVAL);
  mnk_model_options o = MNK_MODEL_OPTIONS_INIT;
  o.version = 2;
  EXPECT_EQ(mnk_model_open(&m, path_.c_str(), &o), MNK_EVERSION);
  o = mnk_model_options MNK_MODEL_OPTIONS_INIT;
  o.verify = 5;
  EXPECT_EQ(mnk_model_open(&m, path_.c_str(), &o), MNK_EINVAL);

  mnk_model* good = nullptr;
  ASSERT_EQ(mnk_model_open(&good, path_.c_str(), nullptr), MNK_OK);
  mnk_model_section_info info = MNK_MODEL_SECTION_INFO_INIT;
  ASSERT_EQ(mnk_model_section_describe(good, 0, &info), MNK_OK);
  mnk_model_free(good);
  std::string bytes = mnk::io::read_file_bytes(path_);
  bytes[info.offset + 5] ^= 0x20;  // inside the first section's payload
  mnk::io::write_file_bytes(path_, bytes);
  EXPECT_EQ(mnk_model_open(&m, path_.c_str(), nullptr), MNK_ECORRUPT);
  EXPECT_NE(last_message().find("mnk_model_open: model file '"), std::string::npos) << last_message();
  EXPECT_NE(last_message().find("checksum mismatch"), std::string::npos) << last_message();
  o.verify = MNK_MODEL_VERIFY_ON_ACCESS;
  ASSERT_EQ(mnk_model_open(&m, path_.c_str(), &o), MNK_OK) << last_message();
  EXPECT_EQ(mnk_model_verify(m), MNK_ECORRUPT);
  mnk_model_free(m);

  mnk::io::write_file_bytes(path_, bytes.substr(0, 100));
  EXPECT_EQ(mnk_model_open(&m, path_.c_str(), nullptr), MNK_ECORRUPT);
  EXPECT_NE(last_message().find("truncated"), std::string::npos);

  bytes = mnk::io::read_file_bytes(path_);
  mnk::io::write_file_bytes(path_, "solid x\nfacet normal 0 0 1\n");
  EXPECT_EQ(mnk_model_open(&m, path_.c_str(), nullptr), MNK_EFORMAT);

  mnk_model_free(nullptr);
  EXPECT_EQ(mnk_model_section_count(nullptr), 0u);
  EXPECT_EQ(mnk_model_provenance_count(nullptr), 0u);
  EXPECT_EQ(mnk_model_verify(nullptr), MNK_EINVAL);
  EXPECT_STREQ(mnk_model_type_name(10), "f32");
  EXPECT_STREQ(mnk_model_type_name(14), "q16");
  EXPECT_STREQ(mnk_model_type_name(15), "unknown");
  EXPECT_STREQ(mnk_model_type_name(0x10000u + 10u), "unknown");
  uint32_t major = 0, minor = 0;
  mnk_model_format_supported(&major, &minor);
  EXPECT_EQ(major, mnk::model::kFormatMajor);
  EXPECT_EQ(minor, mnk::model::kFormatMinor);
}

}  // namespace
