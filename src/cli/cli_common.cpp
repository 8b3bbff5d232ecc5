#include "cli_common.h"

#include <cstdio>

#include "manikin/manikin.h"

namespace cli {

int report_failure(const std::string& context) {
  const mnk_error* e = mnk_error_last();
  std::fprintf(stderr, "manikin: %s: %s (%s)\n", context.c_str(), e->message, mnk_strerror(e->code));
  return kFailure;
}

int usage_error(const std::string& command, const std::string& message, const std::string& usage) {
  std::fprintf(stderr, "manikin %s: %s\nusage: %s\n", command.c_str(), message.c_str(), usage.c_str());
  return kUsage;
}

}  // namespace cli
