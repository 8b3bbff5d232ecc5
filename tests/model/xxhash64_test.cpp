#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "model/model_file.h"
#include "model/xxhash64.h"

namespace {

using mnk::model::xxh64;

std::string hash_of(const std::string& s, std::uint64_t seed = 0) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(xxh64(s.data(), s.size(), seed)));
  return buf;
}

// Expected values computed with the reference implementation (libxxhash 0.8.1, XXH64()).
TEST(Xxh64, MatchesReferenceVectors) {
  EXPECT_EQ(hash_of(""), "ef46db3751d8e999");
  EXPECT_EQ(hash_of("a"), "d24ec4f1a98c6e5b");
  EXPECT_EQ(hash_of("abc"), "44bc2cf5ad770999");
  EXPECT_EQ(hash_of("123456789"), "8cb841db40e6ae83");
  EXPECT_EQ(hash_of("Nobody inspects the spammish repetition"), "fbcea83c8a378bf1");
  EXPECT_EQ(hash_of("abc", 1), "bea9ca8199328908");
  std::string block;
  for (int r = 0; r < 4; ++r)
    for (int i = 0; i < 256; ++i) block += static_cast<char>(i);
  block += "xyz";  // 1027 bytes: 32-byte stripes, then 8-, 4- and 1-byte tails
  EXPECT_EQ(hash_of(block), "e146cb31b65bc21a");
}

TEST(Xxh64, DoesNotDependOnAlignment) {
  std::vector<unsigned char> buf(300);
  for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = static_cast<unsigned char>(i * 37 + 11);
  const std::uint64_t aligned = xxh64(buf.data(), 200);
  std::vector<unsigned char> shifted(301);
  std::memcpy(shifted.data() + 1, buf.data(), 200);
  EXPECT_EQ(xxh64(shifted.data() + 1, 200), aligned);
}

TEST(Xxh64, EveryLengthAndEveryBitMatters) {
  std::vector<unsigned char> buf(70, 0x5A);
  std::vector<std::uint64_t> seen;
  for (std::size_t n = 0; n <= buf.size(); ++n) seen.push_back(xxh64(buf.data(), n));
  for (std::size_t i = 0; i < seen.size(); ++i)
    for (std::size_t j = i + 1; j < seen.size(); ++j) EXPECT_NE(seen[i], seen[j]) << i << " vs " << j;
  const std::uint64_t base = xxh64(buf.data(), buf.size());
  for (std::size_t byte = 0; byte < buf.size(); ++byte)
    for (int bit = 0; bit < 8; ++bit) {
      buf[byte] ^= static_cast<unsigned char>(1 << bit);
      EXPECT_NE(xxh64(buf.data(), buf.size()), base) << "byte " << byte << " bit " << bit;
      buf[byte] ^= static_cast<unsigned char>(1 << bit);
    }
}

// The committed default model was sealed by the project's former hand-written XXH64: every
// section checksum, the table's and the header's must still verify with libxxhash's.
TEST(Xxh64, CommittedDefaultModelStillVerifies) {
  const std::string path = std::string(MANIKIN_SOURCE_DIR) + "/models/default.mnk";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  mnk::model::OpenOptions lazy;
  lazy.verify = mnk::model::Verify::OnAccess;
  const auto file = mnk::model::ModelFile::open(path, lazy);
  EXPECT_NO_THROW(file.verify_all());
  EXPECT_NO_THROW(mnk::model::ModelFile::open(path));  // hashes everything on open
}

}  // namespace
