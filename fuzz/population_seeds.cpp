// Writes the population fuzzer's seed corpus into the folder given as the only argument, with
// the real writer (so the seeds always match the current format) and the small header and
// records of tests/population/population_file_test.cpp: a complete file of three records, an
// unfinished one of two, one with a torn last record, a header alone, and an empty one.
#include <cstdio>
#include <string>

#include "io/mesh_io.h"
#include "population/population_file.h"

using namespace mnk::population;

namespace {

PopulationHeader header() {
  PopulationHeader h;
  h.vertex_count = 4;
  h.reference = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  h.faces = {0, 1, 2, 0, 2, 3};
  h.ansur_columns = {"stature", "weightkg"};
  h.items = {"stature"};
  h.coefficients = {"height", "weight"};
  h.description = "seed";
  return h;
}

PopulationRecord record(int64_t id) {
  PopulationRecord r;
  r.subject_id = id;
  r.split = id % 2 ? mnk::io::Split::Test : mnk::io::Split::Train;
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

void write(const std::string& path, int records, bool finish) {
  PopulationWriter w(path, header(), false);
  for (int k = 1; k <= records; ++k) w.append(record(k));
  if (finish) w.finish();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: population_seeds FOLDER\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    write(dir + "/complete.mnkp", 3, true);
    write(dir + "/unfinished.mnkp", 2, false);
    write(dir + "/header_only.mnkp", 0, false);
    write(dir + "/empty_complete.mnkp", 0, true);
    const std::string two = mnk::io::read_file_bytes(dir + "/unfinished.mnkp");
    mnk::io::write_file_bytes(dir + "/torn.mnkp", two.substr(0, two.size() - 7));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "population_seeds: %s\n", e.what());
    return 1;
  }
  return 0;
}
