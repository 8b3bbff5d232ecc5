// libFuzzer target of the ANSUR II readers (io/ansur_table.h): the subject tables and split.csv.
// They may only refuse input with an mnk::Error; a table they accept has one value per
// measurement column for every subject, each finite and positive, unique ids and a plausible age.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/ansur_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const mnk::io::AnsurTable t = mnk::io::parse_ansur_csv(bytes, "fuzz.csv");
    if (t.subjects.empty() || t.by_id.size() != t.subjects.size()) std::abort();
    for (const auto& s : t.subjects) {
      if (s.values.size() != t.columns.size() || s.id <= 0 || !(s.age_years > 0 && s.age_years < 150)) std::abort();
      for (double v : s.values)
        if (!std::isfinite(v) || v <= 0) std::abort();
      if (&t.subject(s.id) != &s) std::abort();
    }
  } catch (const mnk::Error&) {
  }
  try {
    const auto split = mnk::io::parse_split_csv(bytes, "split.csv");
    if (split.empty()) std::abort();
    for (const auto& [id, which] : split)
      if (id <= 0 || (which != mnk::io::Split::Train && which != mnk::io::Split::Test)) std::abort();
  } catch (const mnk::Error&) {
  }
  return 0;
}
