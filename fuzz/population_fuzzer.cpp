// libFuzzer target of the population file reader (.mnkp) and of resuming such a file. Any
// input may only be refused with an mnk::Error. What reads must be consistent (every record
// sized as the header says; a file read as complete also reads strictly), and a file that
// reads (finished or not) must resume: appending one more record and finishing gives a
// complete file with the old records unchanged and the new one last.
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "population/population_file.h"

namespace {

using namespace mnk::population;

// A scratch file per fuzzing process, on tmpfs when there is one (the writer fsyncs).
const std::string& scratch() {
  static const std::string path =
      std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") + "/mnk-population-fuzz-" +
      std::to_string(getpid()) + ".mnkp";
  return path;
}

void check_sizes(const PopulationFile& f) {
  const PopulationHeader& h = f.header;
  if (h.reference.size() != 3ull * h.vertex_count) std::abort();
  for (const PopulationRecord& r : f.records)
    if (r.vertices.size() != 3ull * h.vertex_count || r.ansur.size() != h.ansur_columns.size() ||
        r.targets.size() != h.items.size() || r.measured.size() != h.items.size() ||
        r.coefficients.size() != h.coefficients.size())
      std::abort();
}

PopulationRecord new_record(const PopulationFile& f) {
  const PopulationHeader& h = f.header;
  PopulationRecord r;
  std::set<int64_t> used;
  for (const PopulationRecord& old : f.records) used.insert(old.subject_id);
  while (used.count(r.subject_id)) ++r.subject_id;  // the first id >= 0 not in the file
  r.ansur.assign(h.ansur_columns.size(), 1.5);
  r.targets.assign(h.items.size(), 2.5);
  r.measured.assign(h.items.size(), 2.25);
  r.coefficients.assign(h.coefficients.size(), 0.5);
  r.vertices = h.reference;
  if (!r.vertices.empty()) r.vertices[0] += 0.125f;
  return r;
}

bool same(const PopulationRecord& a, const PopulationRecord& b) {
  auto bits = [](const std::vector<float>& x, const std::vector<float>& y) {
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), [](float p, float q) {
             return std::memcmp(&p, &q, sizeof p) == 0;
           });
  };
  return a.subject_id == b.subject_id && a.male == b.male && a.split == b.split && bits(a.vertices, b.vertices);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  PopulationFile f;
  try {
    f = parse_population(bytes, "fuzz.mnkp", true);
  } catch (const mnk::Error&) {
    return 0;
  }
  check_sizes(f);
  if (f.complete) {
    const PopulationFile strict = parse_population(bytes, "fuzz.mnkp", false);  // must not throw
    if (strict.records.size() != f.records.size()) std::abort();
  }
  // Resume it: the header is the file's own, so it is compatible.
  const std::string& path = scratch();
  if (FILE* out = std::fopen(path.c_str(), "wb")) {
    const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), out) == bytes.size();
    std::fclose(out);
    if (!ok) return 0;
  }
  try {
    const PopulationRecord extra = new_record(f);
    {
      PopulationWriter w(path, f.header, true);
      if (w.record_count() != f.records.size()) std::abort();
      w.append(extra);
      w.finish();
    }
    const PopulationFile again = read_population(path);
    if (!again.complete || again.records.size() != f.records.size() + 1) std::abort();
    for (std::size_t k = 0; k < f.records.size(); ++k)
      if (!same(again.records[k], f.records[k])) std::abort();
    if (!same(again.records.back(), extra)) std::abort();
  } catch (const mnk::IoError&) {
    // the scratch folder is full or gone: not the reader's fault
  } catch (const mnk::Error& e) {
    std::fprintf(stderr, "population_fuzzer: a file that reads did not resume: %s\n", e.what());
    std::abort();
  }
  std::remove(path.c_str());
  return 0;
}
