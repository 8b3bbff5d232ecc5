#include "population/population_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "core/error.h"
#include "io/mesh_io.h"

namespace mnk::population {
namespace {

PopulationHeader header() {
  PopulationHeader h;
  h.vertex_count = 4;
  h.reference = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  h.faces = {0, 1, 2, 0, 2, 3};
  h.ansur_columns = {"stature", "weightkg"};
  h.items = {"stature"};
  h.coefficients = {"height", "weight"};
  h.description = "test";
  return h;
}

PopulationRecord record(int64_t id) {
  PopulationRecord r;
  r.subject_id = id;
  r.split = id % 2 ? io::Split::Test : io::Split::Train;
  r.male = id % 3 == 0;
  r.age_years = 20 + id;
  r.dod_race = 1;
  r.ansur = {1700.0 + id, 800};
  r.targets = {1700.0 + id};
  r.coefficients = {0.5, 0.25 + 0.01 * id};
  r.measured = {1701.0 + id};
  r.fit_cost = 0.1;
  r.evaluations = 17;
  r.vertices = {0.1f, 0, 0, 1, 0.2f * id, 0, 0, 1, 0, 0, 0, 1.5f};
  return r;
}

struct TempPopulationFile {
  std::string path = (std::filesystem::temp_directory_path() / ("mnk_pop_" + std::to_string(::getpid()) + ".mnkp")).string();
  ~TempPopulationFile() { std::filesystem::remove(path); }
};

TEST(PopulationFile, WritesAndReadsBack) {
  TempPopulationFile f;
  {
    PopulationWriter w(f.path, header(), false);
    for (int64_t id = 1; id <= 3; ++id) w.append(record(id));
    EXPECT_THROW(w.append(record(2)), InvalidInputError);
    w.finish();
    EXPECT_THROW(w.append(record(9)), InvalidInputError);
  }
  const PopulationFile p = read_population(f.path);
  EXPECT_TRUE(p.complete);
  EXPECT_TRUE(p.header.compatible_with(header()));
  EXPECT_EQ(p.header.description, "test");
  ASSERT_EQ(p.records.size(), 3u);
  const auto& r = p.records[1];
  const auto e = record(2);
  EXPECT_EQ(r.subject_id, 2);
  EXPECT_EQ(r.split, io::Split::Train);
  EXPECT_EQ(r.ansur, e.ansur);
  EXPECT_EQ(r.coefficients, e.coefficients);
  EXPECT_EQ(r.measured, e.measured);
  EXPECT_EQ(r.vertices, e.vertices);
  EXPECT_EQ(r.evaluations, 17);
}

TEST(PopulationFile, ResumeSkipsDoneSubjectsAndCutsATornRecord) {
  TempPopulationFile f;
  {
    PopulationWriter w(f.path, header(), false);
    w.append(record(1));
    w.append(record(2));
  }  // no trailer: interrupted
  EXPECT_THROW(read_population(f.path), CorruptError);
  EXPECT_EQ(read_population(f.path, true).records.size(), 2u);
  // Tear the last record as a crash mid-write would.
  std::filesystem::resize_file(f.path, std::filesystem::file_size(f.path) - 7);
  EXPECT_THROW(read_population(f.path, true), CorruptError);
  {
    PopulationWriter w(f.path, header(), true);
    EXPECT_TRUE(w.contains(1));
    EXPECT_FALSE(w.contains(2));
    w.append(record(2));
    w.append(record(3));
    w.finish();
  }
  {
    PopulationWriter w(f.path, header(), true);  // resuming a finished file reopens it
    EXPECT_EQ(w.record_count(), 3u);
    w.append(record(4));
    w.finish();
  }
  const PopulationFile p = read_population(f.path);
  ASSERT_EQ(p.records.size(), 4u);
  EXPECT_EQ(p.records[3].subject_id, 4);
  // Resuming with other settings is refused.
  PopulationHeader other = header();
  other.items = {"weight"};
  EXPECT_THROW(PopulationWriter(f.path, other, true), InvalidInputError);
}

TEST(PopulationFile, DamageIsDetected) {
  TempPopulationFile f;
  {
    PopulationWriter w(f.path, header(), false);
    for (int64_t id = 1; id <= 3; ++id) w.append(record(id));
    w.finish();
  }
  const std::string good = io::read_file_bytes(f.path);
  auto flip = [&](std::size_t at) {
    std::string b = good;
    b[at] ^= 0x01;
    io::write_file_bytes(f.path, b);
  };
  flip(good.size() / 2);  // inside a record: checksum mismatch
  EXPECT_THROW(read_population(f.path), CorruptError);
  flip(20);  // the header
  EXPECT_THROW(read_population(f.path), CorruptError);
  flip(good.size() - 10);  // the trailer
  EXPECT_THROW(read_population(f.path), CorruptError);
  flip(4);  // the version
  EXPECT_THROW(read_population(f.path), VersionError);
  io::write_file_bytes(f.path, "not a population file at all");
  EXPECT_THROW(read_population(f.path), FormatError);
  PopulationRecord bad = record(5);
  bad.vertices.pop_back();
  PopulationWriter w(f.path, header(), false);
  EXPECT_THROW(w.append(bad), InvalidInputError);
}

// Found writing population_fuzzer's resume invariant: a NaN in the reference body made a
// header incompatible with itself (NaN != NaN), so a file that read could not be resumed.
// Non-finite coordinates are damage: the reader refuses them, in the header and in a record.
TEST(PopulationFile, NonFiniteCoordinatesAreCorrupt) {
  TempPopulationFile f;
  PopulationHeader h = header();
  h.reference[4] = std::numeric_limits<float>::quiet_NaN();
  {
    PopulationWriter w(f.path, h, false);
    w.finish();
  }
  EXPECT_THROW(read_population(f.path), CorruptError);
  {
    PopulationWriter w(f.path, header(), false);
    PopulationRecord r = record(1);
    r.vertices[7] = std::numeric_limits<float>::infinity();
    w.append(r);
    w.finish();
  }
  try {
    read_population(f.path);
    ADD_FAILURE() << "no error";
  } catch (const CorruptError& e) {
    EXPECT_NE(std::string(e.what()).find("record 0: the body has a non-finite coordinate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mnk::population
