#include "cli_common.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>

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

std::string json_string(const char* s) {
  std::string out = "\"";
  for (; *s; ++s) {
    const unsigned char c = static_cast<unsigned char>(*s);
    if (c == '"' || c == '\\')
      out += '\\', out += static_cast<char>(c);
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else
      out += static_cast<char>(c);
  }
  return out + "\"";
}

bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (*end || errno == ERANGE) return false;
  out = v;
  return true;
}

bool parse_uint64(const std::string& s, uint64_t& out) {
  if (s.empty() || s[0] < '0' || s[0] > '9') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (*end || errno == ERANGE) return false;
  out = v;
  return true;
}

bool parse_uint(const std::string& s, uint32_t& out) {
  uint64_t v = 0;
  if (!parse_uint64(s, v) || v > 0xFFFFFFFFull) return false;
  out = static_cast<uint32_t>(v);
  return true;
}

int draw_progress(const char* stage, uint64_t done, uint64_t total, void* payload) {
  ProgressBar& bar = *static_cast<ProgressBar*>(payload);
  const std::string name = stage ? stage : "";
  if (name != bar.stage) {
    end_progress(bar);
    bar.stage = name;
    bar.start = std::chrono::steady_clock::now();
    bar.first = UINT64_MAX;
  }
  if (bar.first == UINT64_MAX) bar.first = done;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - bar.start).count();
  const double rate = done > bar.first && secs > 0 ? static_cast<double>(done - bar.first) / secs : 0.0;
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::string line(static_cast<std::size_t>(filled), '#');
  line.resize(width, '.');
  const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
  std::fprintf(stderr, "\r%s [%s] %llu/%llu  %.2f %s/s  %4.0f s left ", bar.stage.c_str(), line.c_str(),
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), rate, bar.unit.c_str(), eta);
  bar.open = done != total;
  if (!bar.open) std::fprintf(stderr, "\n");
  std::fflush(stderr);
  return 0;
}

void end_progress(ProgressBar& bar) {
  if (bar.open) std::fprintf(stderr, "\n");
  bar.open = false;
}

}  // namespace cli
