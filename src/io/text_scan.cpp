#include "io/text_scan.h"

#include <charconv>

namespace mnk::io {

std::string format_double(double v) {
  // Shortest representation that reads back to the same double (exact round trip).
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, ec == std::errc() ? p : buf);
}

}  // namespace mnk::io
