// Writing, opening and re-saving model files; typed sections; mmap and read backings.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/float16.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/model_test_util.h"
#include "model/quantize16.h"
#include "support/test_data.h"

namespace {

using namespace mnk::model;
using mnk::test::small_model_writer;
using mnk::test::temp_path;

ModelFile parse(const std::string& bytes, Verify verify = Verify::OnOpen) {
  return ModelFile::parse(FileBytes::copy_of(bytes.data(), bytes.size()), "test.mnk", verify);
}

TEST(ModelFile, LayoutFollowsTheSpec) {
  const std::string b = small_model_writer().serialize();
  EXPECT_EQ(b.compare(0, 8, "MNKMODEL"), 0);
  const ModelFile f = parse(b);
  EXPECT_EQ(f.major_version(), kFormatMajor);
  EXPECT_EQ(f.minor_version(), kFormatMinor);
  ASSERT_EQ(f.sections().size(), 9u);
  EXPECT_EQ(f.sections()[0].name, "template.vertices");
  std::uint64_t previous_end = kHeaderSize + 9 * kEntrySize;
  for (const SectionInfo& s : f.sections()) {
    EXPECT_EQ(s.offset % kAlignment, 0u) << s.name;
    EXPECT_GE(s.offset, previous_end) << s.name;
    EXPECT_EQ(s.offset, align_up(previous_end)) << "no gap beyond the alignment: " << s.name;
    previous_end = s.offset + s.size;
  }
  EXPECT_EQ(b.size(), previous_end);
}

TEST(ModelFile, ArraysReadBackInPlaceWithTheirShapes) {
  const ModelFile f = parse(small_model_writer().serialize());
  const mnk::TriMesh sphere = mnk::test::icosphere(1);
  const auto V = matrix_view<double>(f, "template.vertices");
  ASSERT_EQ(V.rows(), sphere.V.rows());
  ASSERT_EQ(V.cols(), 3);
  EXPECT_EQ((V - sphere.V).cwiseAbs().maxCoeff(), 0.0);
  const auto F = matrix_view<std::int32_t>(f, "template.faces");
  EXPECT_TRUE((F.array() == sphere.F.array()).all());
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(F.data()) % kAlignment, 0u);
  const ArrayView<std::int32_t> lm = array_view<std::int32_t>(f, "landmarks");
  ASSERT_EQ(lm.dims, (std::vector<std::uint64_t>{5}));
  EXPECT_EQ(lm.data[4], 41);
  EXPECT_EQ(read_text(f, "measure.items"), "stature\nchest circumference\nwaist circumference\n");
  const auto kv = read_key_values(f, kProvenanceSection);
  ASSERT_EQ(kv.size(), 3u);
  EXPECT_EQ(kv[0].first, "build.k");
  EXPECT_EQ(kv[0].second, "500");
  EXPECT_EQ(kv[2].first, "input.population.xxh64");
  EXPECT_EQ(f.payload("empty").size(), 0u);
}

TEST(ModelFile, EncodedSamplesDecodeWithinTheirBounds) {
  const ModelFile f = parse(small_model_writer().serialize());
  const auto mean = array_view<float>(f, "gender.female.samples.mean");
  std::vector<std::uint64_t> dims;
  const std::vector<float> f16 = read_floats(f, "gender.female.samples.f16", &dims);
  EXPECT_EQ(dims, (std::vector<std::uint64_t>{7, 30}));
  const std::vector<float> q16 = read_floats(f, "gender.female.samples.iic", &dims);
  EXPECT_EQ(dims, (std::vector<std::uint64_t>{7, 30}));
  // The same values as the helper wrote: the first row is the "mean" array.
  const auto value = [](std::size_t i) { return 0.01f * static_cast<float>(i % 17) - 0.05f * static_cast<float>(i / 30); };
  for (std::size_t i = 0; i < 30; ++i) EXPECT_EQ(mean.data[i], value(i));
  const std::string_view q16_bytes = f.payload("gender.female.samples.iic");
  for (std::size_t i = 0; i < 7 * 30; ++i) {
    const float x = value(i);
    EXPECT_LE(std::abs(f16[i] - x), std::max(std::abs(x) * 0x1p-11f, 0x1p-25f)) << i;
    Quant16Row row;
    std::memcpy(&row, q16_bytes.data() + (i / 30) * sizeof row, sizeof row);
    EXPECT_LE(std::abs(q16[i] - x), quant16_error_bound(row, 0.5f)) << i;
  }
}

TEST(ModelFile, WrongTypeOrMissingSectionsAreNamed) {
  const ModelFile f = parse(small_model_writer().serialize());
  try {
    (void)matrix_view<float>(f, "template.vertices");
    FAIL();
  } catch (const mnk::FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("'template.vertices' holds f64 data, f32 was expected"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)matrix_view<std::int32_t>(f, "landmarks"), mnk::FormatError);  // rank 1
  EXPECT_THROW((void)read_text(f, "landmarks"), mnk::FormatError);
  EXPECT_THROW((void)read_floats(f, "landmarks"), mnk::FormatError);
  try {
    (void)f.section("gender.male.samples.iic");
    FAIL();
  } catch (const mnk::NotFoundError& e) {
    EXPECT_NE(std::string(e.what()).find("no section 'gender.male.samples.iic'"), std::string::npos);
  }
  EXPECT_EQ(f.find("nope"), -1);
}

TEST(ModelFile, WriterRefusesBadSections) {
  ModelWriter w;
  EXPECT_THROW(w.add("", DType::Bytes, {}, ""), mnk::InvalidInputError);
  EXPECT_THROW(w.add(std::string(64, 'x'), DType::Bytes, {}, ""), mnk::InvalidInputError);
  EXPECT_NO_THROW(w.add(std::string(63, 'x'), DType::Bytes, {}, ""));
  EXPECT_THROW(w.add("has space", DType::Bytes, {}, ""), mnk::InvalidInputError);
  EXPECT_THROW(w.add("f", DType::F32, {2, 3}, std::string(20, '\0')), mnk::InvalidInputError);
  EXPECT_THROW(w.add("r", DType::F32, {1, 1, 1, 1, 1}, std::string(4, '\0')), mnk::InvalidInputError);
  EXPECT_THROW(w.add("t", DType::Text, {3}, "abc"), mnk::InvalidInputError);
  EXPECT_NO_THROW(w.add("ok", DType::F32, {2, 3}, std::string(24, '\0')));
  EXPECT_THROW(w.add("ok", DType::F32, {2, 3}, std::string(24, '\0')), mnk::InvalidInputError);
  EXPECT_THROW(add_text(w, "bad.utf8", "ab\xC3"), mnk::InvalidInputError);
  EXPECT_THROW(add_text(w, "nul", std::string("a\0b", 3)), mnk::InvalidInputError);
  EXPECT_THROW(add_key_values(w, "kv", {{"", "x"}}), mnk::InvalidInputError);
  const float big = 1e6f;
  EXPECT_THROW(add_float16(w, "big", &big, {1}), mnk::RangeError);
  // A shape whose element count overflows is refused before anything is read or allocated.
  EXPECT_THROW(add_array(w, "huge", &big, {1ull << 40, 1ull << 40}), mnk::InvalidInputError);
  EXPECT_THROW(add_array(w, "huge", &big, {1ull << 62}), mnk::InvalidInputError);
}

TEST(ModelFile, Utf8Validation) {
  EXPECT_EQ(find_bad_utf8("plain ascii"), std::string_view::npos);
  EXPECT_EQ(find_bad_utf8("Gr\xC3\xB6\xC3\x9F" "e \xE2\x82\xAC \xF0\x9F\x98\x80"), std::string_view::npos);
  EXPECT_EQ(find_bad_utf8("ab\xC0\xAF"), 2u);          // overlong '/'
  EXPECT_EQ(find_bad_utf8("\xED\xA0\x80"), 0u);        // a UTF-16 surrogate
  EXPECT_EQ(find_bad_utf8("x\xF4\x90\x80\x80"), 1u);  // beyond U+10FFFF
  EXPECT_EQ(find_bad_utf8("abc\xE2\x82"), 3u);          // cut short
  EXPECT_EQ(find_bad_utf8("a\x80"), 1u);                 // a lone continuation byte
  EXPECT_EQ(find_bad_utf8(std::string_view("a\0b", 3)), 1u);
}

TEST(ModelFile, SaveOpenSaveIsByteIdentical) {
  const std::string path = temp_path("a.mnk");
  const std::string again = temp_path("b.mnk");
  const ModelWriter w = small_model_writer();
  w.write(path);
  // Deterministic: a second build of the same content gives the same bytes.
  EXPECT_EQ(small_model_writer().serialize(), w.serialize());
  {
    const ModelFile f = ModelFile::open(path);
    ModelWriter::copy_of(f).write(again);
  }
  EXPECT_EQ(mnk::io::read_file_bytes(path), mnk::io::read_file_bytes(again));
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(path).parent_path()))
    EXPECT_EQ(e.path().string().find(path + ".partial"), std::string::npos) << e.path();
  std::remove(path.c_str());
  std::remove(again.c_str());
}

TEST(ModelFile, UnknownSectionTypesAreKeptAndSkipped) {
  ModelWriter w = small_model_writer();
  w.add("future.thing", static_cast<DType>(77), {3, 2}, "opaque bytes of a newer writer");
  const std::string b = w.serialize();
  const ModelFile f = parse(b);
  const SectionInfo& s = f.section("future.thing");
  EXPECT_FALSE(s.known_type());
  EXPECT_EQ(dtype_name(s.dtype), "type 77");
  EXPECT_THROW((void)read_floats(f, "future.thing"), mnk::FormatError);
  EXPECT_EQ(matrix_view<double>(f, "template.vertices").rows(), 42);
  EXPECT_EQ(ModelWriter::copy_of(f).serialize(), b);
}

TEST(ModelFile, NewerMinorVersionsAndAdvisoryFlagsAreRead) {
  std::string b = small_model_writer().serialize();
  mnk::test::poke<std::uint16_t>(b, header_at::kMinor, 7);
  mnk::test::poke<std::uint32_t>(b, header_at::kFlags, 0x00010000u);  // advisory bit
  mnk::test::reseal(b);
  const ModelFile f = parse(b);
  EXPECT_EQ(f.minor_version(), 7);
  EXPECT_EQ(f.flags(), 0x00010000u);
}

TEST(ModelFile, MappedAndReadBackingsAgree) {
  const std::string path = temp_path("m.mnk");
  small_model_writer().write(path);
  const ModelFile mapped = ModelFile::open(path, {Verify::OnOpen, Backing::Map});
  const ModelFile read = ModelFile::open(path, {Verify::OnOpen, Backing::Read});
  EXPECT_TRUE(mapped.mapped());
  EXPECT_FALSE(read.mapped());
  ASSERT_EQ(mapped.sections().size(), read.sections().size());
  for (std::size_t i = 0; i < mapped.sections().size(); ++i) {
    EXPECT_EQ(mapped.sections()[i].name, read.sections()[i].name);
    EXPECT_EQ(mapped.payload(i), read.payload(i));
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(read.payload(i).data()) % kAlignment, 0u);
  }
  EXPECT_EQ(read_floats(mapped, "gender.female.samples.iic"), read_floats(read, "gender.female.samples.iic"));
  std::remove(path.c_str());
}

TEST(ModelFile, MissingFilesAreIoErrors) {
  EXPECT_THROW(ModelFile::open("/nonexistent/dir/x.mnk"), mnk::IoError);
  EXPECT_THROW(ModelFile::open("/nonexistent/dir/x.mnk", {Verify::OnOpen, Backing::Read}), mnk::IoError);
  for (Backing b : {Backing::Auto, Backing::Map, Backing::Read})
    EXPECT_THROW(ModelFile::open("/tmp", {Verify::OnOpen, b}), mnk::IoError);
}

TEST(ModelFile, LazyVerificationIsThreadSafe) {
  std::string b = small_model_writer().serialize();
  const ModelFile good = parse(b, Verify::OnAccess);
  const std::size_t bad_index = static_cast<std::size_t>(good.find("landmarks"));
  b[static_cast<std::size_t>(good.sections()[bad_index].offset) + 2] ^= 0x10;
  const ModelFile f = parse(b, Verify::OnAccess);  // structure intact: opens
  std::atomic<int> failures{0}, successes{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (std::size_t i = 0; i < f.sections().size(); ++i) {
        try {
          (void)f.payload(i);
          ++successes;
        } catch (const mnk::CorruptError&) {
          ++failures;
        }
      }
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures.load(), 4);
  EXPECT_EQ(successes.load(), 4 * static_cast<int>(f.sections().size() - 1));
  EXPECT_THROW(f.verify_all(), mnk::CorruptError);
}

// The fuzzer's seeds (fuzz/corpus/model/) stay valid files of the current format: small.mnk is
// what the test model serializes to today (regenerate it with build/tests/model/model_fixture).
TEST(ModelFile, FuzzSeedsAreCurrent) {
  const std::string dir = std::string(MANIKIN_SOURCE_DIR) + "/fuzz/corpus/model/";
  EXPECT_EQ(mnk::io::read_file_bytes(dir + "small.mnk"), small_model_writer().serialize());
  EXPECT_EQ(mnk::io::read_file_bytes(dir + "empty.mnk"), ModelWriter().serialize());
  EXPECT_NO_THROW(ModelFile::open(dir + "small.mnk"));
  EXPECT_TRUE(ModelFile::open(dir + "empty.mnk").sections().empty());
}

}  // namespace
