// Fuzz-style corruption of a model file: every truncation, a flip of every byte, structural
// edits behind valid checksums, random mutations. Each must give the right error, never a crash
// or a silently wrong model (run under ASan + UBSan too).
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "core/error.h"
#include "model/model_file.h"
#include "model/model_sections.h"
#include "model/model_test_util.h"

namespace {

using namespace mnk::model;
using mnk::test::peek;
using mnk::test::poke;
using mnk::test::reseal;

struct Outcome {
  int code = MNK_OK;
  std::string message;
};

Outcome open_bytes(const std::string& b, Verify verify = Verify::OnOpen) {
  try {
    const ModelFile f = ModelFile::parse(FileBytes::copy_of(b.data(), b.size()), "x.mnk", verify);
    f.verify_all();
  } catch (const mnk::Error& e) {
    return {e.code(), e.what()};
  }
  return {};
}

// Every typed read a model consumer might do; any failure must be a typed error.
void read_everything(const ModelFile& f) {
  for (std::size_t i = 0; i < f.sections().size(); ++i) {
    const SectionInfo& s = f.sections()[i];
    try {
      (void)f.payload(i);
      if (!s.known_type()) continue;
      switch (s.type()) {
        case DType::F32:
        case DType::F16:
        case DType::Q16: (void)read_floats(f, s.name); break;
        case DType::Text: (void)read_text(f, s.name); break;
        case DType::KeyValue: (void)read_key_values(f, s.name); break;
        case DType::F64: if (s.rank == 2) (void)matrix_view<double>(f, s.name).sum(); break;
        case DType::I32: (void)array_view<std::int32_t>(f, s.name); break;
        default: break;
      }
    } catch (const mnk::Error&) {
    }
  }
}

class Corruption : public ::testing::Test {
 protected:
  void SetUp() override {
    good_ = mnk::test::small_model_writer().serialize();
    layout_ = std::make_unique<ModelFile>(ModelFile::parse(FileBytes::copy_of(good_.data(), good_.size()), "good"));
  }
  std::size_t entry(const std::string& name) const {
    return kHeaderSize + static_cast<std::size_t>(layout_->find(name)) * kEntrySize;
  }
  // The error a single damaged byte at `at` must cause.
  int expected_code(std::size_t at, std::uint16_t major_after) const {
    if (at < 8) return MNK_EFORMAT;
    if (at < 10) return major_after == 0 ? MNK_ECORRUPT : MNK_EVERSION;
    return MNK_ECORRUPT;
  }
  std::string good_;
  std::unique_ptr<ModelFile> layout_;
};

TEST_F(Corruption, TheUndamagedFileOpens) { EXPECT_EQ(open_bytes(good_).code, MNK_OK) << open_bytes(good_).message; }

TEST_F(Corruption, EveryTruncationIsRefused) {
  for (std::size_t n = 0; n < good_.size(); ++n) {
    const Outcome o = open_bytes(good_.substr(0, n));
    ASSERT_EQ(o.code, MNK_ECORRUPT) << "length " << n << ": " << o.message;
    ASSERT_NE(o.message.find("truncated"), std::string::npos) << o.message;
  }
  const Outcome longer = open_bytes(good_ + std::string(64, '\0'));
  EXPECT_EQ(longer.code, MNK_ECORRUPT);
  EXPECT_NE(longer.message.find("64 more than the header records"), std::string::npos) << longer.message;
}

TEST_F(Corruption, EveryFlippedByteIsRefused) {
  for (unsigned char mask : {0x01, 0x80, 0xFF}) {
    for (std::size_t at = 0; at < good_.size(); ++at) {
      std::string b = good_;
      b[at] = static_cast<char>(b[at] ^ mask);
      const int want = expected_code(at, peek<std::uint16_t>(b, header_at::kMajor));
      const Outcome eager = open_bytes(b, Verify::OnOpen);
      ASSERT_EQ(eager.code, want) << "byte " << at << " ^ " << int(mask) << ": " << eager.message;
      // Lazily verified, the damage shows at the latest when the sections are checked.
      const Outcome lazy = open_bytes(b, Verify::OnAccess);
      ASSERT_EQ(lazy.code, want) << "byte " << at << ": " << lazy.message;
    }
  }
}

TEST_F(Corruption, ChecksumMessagesNameTheSectionAndBothValues) {
  const SectionInfo& s = layout_->section("landmarks");
  std::string b = good_;
  b[static_cast<std::size_t>(s.offset)] ^= 1;
  const Outcome o = open_bytes(b);
  EXPECT_EQ(o.code, MNK_ECORRUPT);
  EXPECT_NE(o.message.find("section 'landmarks'"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("stored " + hex64(s.hash)), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("computed 0x"), std::string::npos) << o.message;

  b = good_;
  b[20] ^= 4;
  EXPECT_NE(open_bytes(b).message.find("header"), std::string::npos);
  b = good_;
  b[kHeaderSize + 3] ^= 4;
  EXPECT_NE(open_bytes(b).message.find("section-table checksum mismatch"), std::string::npos);
}

TEST_F(Corruption, FutureAndBogusVersionsAreRefused) {
  std::string b = good_;
  poke<std::uint16_t>(b, header_at::kMajor, 2);
  poke<std::uint16_t>(b, header_at::kMinor, 3);
  // No reseal: a newer major may lay its header out differently, so it is refused unread.
  Outcome o = open_bytes(b);
  EXPECT_EQ(o.code, MNK_EVERSION);
  EXPECT_NE(o.message.find("format version 2.3"), std::string::npos) << o.message;
  EXPECT_NE(o.message.find("format 1.0"), std::string::npos) << o.message;

  b = good_;
  poke<std::uint16_t>(b, header_at::kMajor, 0);
  EXPECT_EQ(open_bytes(b).code, MNK_ECORRUPT);

  b = good_;
  poke<std::uint32_t>(b, header_at::kFlags, 0x4u);  // a required feature nobody defined
  reseal(b);
  o = open_bytes(b);
  EXPECT_EQ(o.code, MNK_EVERSION);
  EXPECT_NE(o.message.find("requires features"), std::string::npos) << o.message;

  b = good_;
  poke<std::uint32_t>(b, entry("landmarks") + entry_at::kFlags, 0x1u);
  reseal(b);
  o = open_bytes(b);
  EXPECT_EQ(o.code, MNK_EVERSION);
  EXPECT_NE(o.message.find("section 'landmarks' requires features"), std::string::npos) << o.message;
}

TEST_F(Corruption, NotAModelFile) {
  const Outcome o = open_bytes("# OBJ file\nv 0 0 0\n" + std::string(100, ' '));
  EXPECT_EQ(o.code, MNK_EFORMAT);
  EXPECT_NE(o.message.find("not a manikin model file"), std::string::npos) << o.message;
  EXPECT_EQ(open_bytes("").code, MNK_ECORRUPT);
}

// Edits behind valid checksums: the structural rules have to catch them.
TEST_F(Corruption, StructuralRulesHoldBehindValidChecksums) {
  struct Case {
    const char* what;
    std::function<void(std::string&)> edit;
    const char* message;
  };
  const std::size_t lm = entry("landmarks");
  const std::size_t faces = entry("template.faces");
  const std::uint64_t size = good_.size();
  const std::vector<Case> cases = {
      {"offset past the end", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kOffset, size + 64 * 10); },
       "extends past the end of the file"},
      {"size past the end", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kSize, ~0ull - 8); },
       "extends past the end of the file"},
      {"misaligned", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kOffset, peek<std::uint64_t>(b, lm + entry_at::kOffset) + 8); },
       "is not a multiple of 64"},
      {"overlap", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kOffset, peek<std::uint64_t>(b, faces + entry_at::kOffset)); },
       "overlaps section"},
      {"over the table", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kOffset, kHeaderSize); },
       "overlaps"},
      {"duplicate name", [&](std::string& b) { std::memcpy(&b[lm], "template.faces\0", 15); },
       "two sections are named 'template.faces'"},
      {"shape and size disagree", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kDims, 6); },
       "i32 [6] needs 24 bytes, the table records 20"},
      {"shape overflow", [&](std::string& b) {
         poke<std::uint16_t>(b, lm + entry_at::kRank, 2);
         poke<std::uint64_t>(b, lm + entry_at::kDims, 1ull << 40);
         poke<std::uint64_t>(b, lm + entry_at::kDims + 8, 1ull << 40);
       }, "is invalid"},
      {"rank too high", [&](std::string& b) { poke<std::uint16_t>(b, lm + entry_at::kRank, 5); }, "rank 5 exceeds 4"},
      {"dimension beyond rank", [&](std::string& b) { poke<std::uint64_t>(b, lm + entry_at::kDims + 24, 1); },
       "beyond its rank"},
      {"name without NUL", [&](std::string& b) { std::memset(&b[lm], 'a', kNameCapacity); }, "not NUL-terminated"},
      {"empty name", [&](std::string& b) { b[lm] = '\0'; }, "the name is empty"},
      {"name with a control byte", [&](std::string& b) { b[lm + 2] = '\n'; }, "not printable ASCII"},
      {"garbage after the name", [&](std::string& b) { b[lm + 40] = 'z'; }, "padding after the name"},
      {"table past the end", [&](std::string& b) { poke<std::uint32_t>(b, header_at::kSectionCount, 1000000); },
       "does not lie within the file"},
      {"table inside the header", [&](std::string& b) { poke<std::uint64_t>(b, header_at::kTableOffset, 8); },
       "does not lie within the file"},
      {"small entries", [&](std::string& b) { poke<std::uint32_t>(b, header_at::kEntrySize, 64); }, "entry size 64"},
      {"text with a rank", [&](std::string& b) {
         const std::size_t t = entry("measure.items");
         poke<std::uint16_t>(b, t + entry_at::kRank, 1);
         poke<std::uint64_t>(b, t + entry_at::kDims, 3);
       }, "has rank 0, not 1"},
      {"header size past the file", [&](std::string& b) { poke<std::uint32_t>(b, header_at::kHeaderSize, 1u << 30); },
       "header size"},
  };
  for (const Case& c : cases) {
    std::string b = good_;
    c.edit(b);
    reseal(b);
    const Outcome o = open_bytes(b);
    EXPECT_EQ(o.code, MNK_ECORRUPT) << c.what << ": " << o.message;
    EXPECT_NE(o.message.find(c.message), std::string::npos) << c.what << ": " << o.message;
  }
}

TEST_F(Corruption, NonZeroPaddingIsRefused) {
  const SectionInfo& s = layout_->section("landmarks");  // 20 bytes: 44 bytes of padding follow
  std::string b = good_;
  b[static_cast<std::size_t>(s.offset + s.size + 3)] = 1;
  const Outcome o = open_bytes(b);
  EXPECT_EQ(o.code, MNK_ECORRUPT);
  EXPECT_NE(o.message.find("padding before section"), std::string::npos) << o.message;
}

TEST_F(Corruption, MalformedKeyValuesAreParseErrors) {
  const auto try_payload = [](const std::string& payload) {
    ModelWriter w;
    w.add("kv", DType::KeyValue, {}, payload);
    const std::string b = w.serialize();
    const ModelFile f = ModelFile::parse(FileBytes::copy_of(b.data(), b.size()), "kv.mnk");
    try {
      (void)read_key_values(f, "kv");
    } catch (const mnk::Error& e) {
      return Outcome{e.code(), e.what()};
    }
    return Outcome{};
  };
  const auto u32 = [](std::uint32_t v) { return std::string(reinterpret_cast<const char*>(&v), 4); };
  EXPECT_EQ(try_payload(u32(1) + u32(1) + "a" + u32(1) + "b").code, MNK_OK);
  const std::vector<std::pair<std::string, const char*>> bad = {
      {"", "pair count runs past the end"},
      {u32(5), "5 pairs cannot fit"},
      {u32(1) + u32(100) + "abc" + u32(0), "a key of 100 bytes runs past the end"},
      {u32(1) + u32(1) + "a" + u32(9) + "b", "a value of 9 bytes runs past the end"},
      {u32(1) + u32(0) + u32(1) + "b", "an empty key"},
      {u32(2) + u32(1) + "b" + u32(0) + u32(1) + "a" + u32(0), "is not after the previous key"},
      {u32(2) + u32(1) + "a" + u32(0) + u32(1) + "a" + u32(0), "is not after the previous key"},
      {u32(1) + u32(1) + "\xFF" + u32(0), "invalid UTF-8"},
      {u32(1) + u32(1) + "a" + u32(0) + "zz", "2 bytes follow the last pair"},
  };
  for (const auto& [payload, message] : bad) {
    const Outcome o = try_payload(payload);
    EXPECT_EQ(o.code, MNK_EPARSE) << message << ": " << o.message;
    EXPECT_NE(o.message.find(message), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("section 'kv'"), std::string::npos) << o.message;
  }
}

// Random damage, resealed two times in three so it reaches the structural checks and the typed
// readers. Any outcome but a crash, a non-typed exception or a sanitizer report is fine.
TEST_F(Corruption, RandomMutationsNeverCrash) {
  std::mt19937_64 rng(20261215);
  int opened = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    std::string b = good_;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const std::size_t at = rng() % b.size();
      switch (rng() % 3) {
        case 0: b[at] = static_cast<char>(rng()); break;
        case 1: poke<std::uint64_t>(b, std::min(at, b.size() - 8), rng() >> (rng() % 64)); break;
        default: b.resize(at); break;
      }
      if (b.size() < 16) break;
    }
    switch (rng() % 3) {
      case 0: break;
      case 1: reseal(b); break;
      default: mnk::test::reseal_all(b); break;  // damaged payloads reach the typed readers
    }
    for (Verify v : {Verify::OnOpen, Verify::OnAccess}) {
      try {
        const ModelFile f = ModelFile::parse(FileBytes::copy_of(b.data(), b.size()), "fuzz", v);
        ++opened;
        read_everything(f);
      } catch (const mnk::Error&) {
      }
    }
  }
  EXPECT_GT(opened, 0);  // some mutations are harmless (e.g. resealed edits of a hash field)
}

}  // namespace
