#include "report_file.h"

#include <cstdio>
#include <exception>

// The one writer of whole files the library uses itself (model files, meshes, population
// reports), compiled into the tool: the C API writes bodies and models, not arbitrary text.
#include "io/atomic_file.h"

namespace cli {

bool write_report(const std::string& path, const std::string& text) {
  try {
    mnk::io::write_file_atomically(path, text);
    return true;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manikin: %s\n", e.what());
    return false;
  }
}

}  // namespace cli
