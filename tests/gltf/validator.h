// The Khronos glTF validator (scripts/validate-gltf.js, installed by scripts/install-deps.sh) as
// a test check. In CI ($CI or $MANIKIN_CI set) node and the validator are part of the setup and
// their absence fails; elsewhere the test is skipped with a message saying what is missing.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/error.h"
#include "core/run_program.h"
#include "io/mesh_io.h"

namespace mnk::gltf::validation {

inline bool in_ci() {
  for (const char* v : {"CI", "MANIKIN_CI"})
    if (const char* s = std::getenv(v); s && *s && std::string(s) != "0" && std::string(s) != "false") return true;
  return false;
}

// Runs the validator on `path`; its report must say ": 0 errors" (exit 2: not installed). A
// skip here skips the calling test (its other checks have run).
inline void expect_valid_gltf(const std::string& path) {
  RunOptions o;
  o.timeout_seconds = 120;
  o.output_path = path + ".validation.txt";
  RunResult r;
  try {
    r = run_program("node", {MANIKIN_GLTF_VALIDATE, path}, o);
  } catch (const NotFoundError& e) {
    if (in_ci()) FAIL() << "node is missing in CI: " << e.what();
    GTEST_SKIP() << "node is not installed (scripts/install-deps.sh): glTF validation skipped";
  }
  const std::string report = io::read_file_bytes(o.output_path);
  if (r.exit_code == 2 && !in_ci())
    GTEST_SKIP() << "the glTF validator is not installed (scripts/install-deps.sh): " << report;
  EXPECT_TRUE(r.ok()) << report;
  EXPECT_NE(report.find(": 0 errors"), std::string::npos) << report;
}

}  // namespace mnk::gltf::validation
