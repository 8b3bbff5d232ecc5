#include "model/input_digest.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/error.h"
#include "io/mesh_io.h"
#include "model/xxhash64.h"

namespace mnk::model {

std::string shared_inputs_digest(const std::string& shared_dir) {
  namespace fs = std::filesystem;
  const fs::path root(shared_dir);
  std::vector<std::string> files;
  for (const char* sub : {"data/ansur2", "data/makehuman-hm08"}) {
    const fs::path dir = root / sub;
    if (!fs::is_directory(dir)) throw NotFoundError(dir.string() + " is not a folder");
    const bool csv_only = std::string(sub) == "data/ansur2";
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      if (csv_only && e.path().extension() != ".csv") continue;
      files.push_back(fs::relative(e.path(), root).generic_string());
    }
  }
  std::sort(files.begin(), files.end());
  std::string record;  // path NUL hash, per file
  for (const std::string& f : files) {
    const std::string bytes = io::read_file_bytes((root / f).string());
    const std::uint64_t h = xxh64(bytes.data(), bytes.size());
    record += f;
    record.push_back('\0');
    record.append(reinterpret_cast<const char*>(&h), sizeof h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(xxh64(record.data(), record.size())));
  return hex;
}

}  // namespace mnk::model
