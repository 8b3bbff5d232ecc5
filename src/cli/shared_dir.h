// Where the CLI finds ../shared (the MakeHuman data the template is built from).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>

namespace cli {

// --shared DIR if given (non-empty `option`), else $MANIKIN_SHARED_DIR, else the folder the
// build was configured with.
inline std::string shared_dir(const std::string& option) {
  if (!option.empty()) return option;
  if (const char* env = std::getenv("MANIKIN_SHARED_DIR"); env && *env) return env;
  return MANIKIN_DEFAULT_SHARED_DIR;
}

// The --shared DIR option of the commands that read ../shared through shared_dir().
inline CLI::Option* add_shared_dir_option(CLI::App& app, std::string& option) {
  return app.add_option("--shared", option, "the shared data folder (default: $MANIKIN_SHARED_DIR, then the configured one)")
      ->type_name("DIR");
}

}  // namespace cli
