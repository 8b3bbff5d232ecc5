// The fuzzers' seed corpus (fuzz/corpus/<format>/) stays meaningful: every seed is read by the
// regular build, except the huge_count.* seeds, which must be refused with a ParseError. The csv
// and ansur seeds are small synthetic files in the format of people files and of ANSUR II.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "core/error.h"
#include "io/ansur_table.h"
#include "io/csv_reader.h"
#include "io/mesh_io.h"
#include "io/target_format.h"

namespace mnk::io {
namespace {

namespace fs = std::filesystem;

void check_seeds(const std::string& folder, const std::function<void(const std::string&)>& read) {
  const fs::path dir = fs::path(MANIKIN_SOURCE_DIR) / "fuzz" / "corpus" / folder;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int seeds = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string path = entry.path().string();
    SCOPED_TRACE(path);
    if (entry.path().stem() == "huge_count")
      EXPECT_THROW(read(path), ParseError);
    else
      EXPECT_NO_THROW(read(path));
    ++seeds;
  }
  EXPECT_GE(seeds, 1);
}

TEST(FuzzCorpus, MeshSeedsAreReadOrRefusedAsIntended) {
  for (const char* folder : {"obj", "ply", "stl", "off"})
    check_seeds(folder, [](const std::string& path) { read_mesh(path); });
}

TEST(FuzzCorpus, TargetSeedsAreRead) {
  check_seeds("target", [](const std::string& path) { read_target(path, 19158); });
}

TEST(FuzzCorpus, CsvSeedsAreRead) {
  check_seeds("csv", [](const std::string& path) { EXPECT_GE(parse_csv(read_file_bytes(path), path).size(), 3u); });
}

TEST(FuzzCorpus, AnsurSeedsAreRead) {
  check_seeds("ansur", [](const std::string& path) {
    if (fs::path(path).stem() == "split")
      EXPECT_EQ(parse_split_csv(read_file_bytes(path), path).size(), 3u);
    else
      EXPECT_GE(parse_ansur_csv(read_file_bytes(path), path).subjects.size(), 2u);
  });
}

}  // namespace
}  // namespace mnk::io
