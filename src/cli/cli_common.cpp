#include "cli_common.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "manikin/manikin.h"

namespace cli {

int report_failure(const std::string& context) {
  const mnk_error* e = mnk_error_last();
  std::fprintf(stderr, "manikin: %s: %s (%s)\n", context.c_str(), e->message, mnk_strerror(e->code));
  return kFailure;
}

int usage_error(const std::string& command, const std::string& message) {
  std::fprintf(stderr, "manikin %s: %s\n'manikin %s --help' describes the options\n", command.c_str(), message.c_str(),
               command.c_str());
  return kUsage;
}

CLI::App command_app(const std::string& command, const std::string& description) {
  return CLI::App(description, "manikin " + command);
}

std::optional<int> parse_options(CLI::App& app, const Args& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes the arguments last first
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return kOk;
  } catch (const CLI::ParseError& e) {
    return usage_error(app.get_name().substr(app.get_name().find(' ') + 1), e.what());
  }
  return std::nullopt;
}

CLI::Option* add_number(CLI::App& app, const std::string& name, double& out, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name,
          [name, &out](const std::string& text) {
            if (!parse_double(text, out)) throw CLI::ValidationError(name + " needs a number, not '" + text + "'");
          },
          help)
      ->type_name("NUMBER")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option* add_count(CLI::App& app, const std::string& name, uint32_t& out, const std::string& help, uint32_t min,
                       uint32_t max) {
  return app
      .add_option_function<std::string>(
          name,
          [name, &out, min, max](const std::string& text) {
            uint32_t v = 0;
            if (!parse_uint(text, v) || v < min || v > max)
              throw CLI::ValidationError(name + " needs a count" +
                                         (min > 0 || max < UINT32_MAX
                                              ? " in [" + std::to_string(min) + ", " + std::to_string(max) + "]"
                                              : std::string()) +
                                         ", not '" + text + "'");
            out = v;
          },
          help)
      ->type_name("N")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

CLI::Option* add_count(CLI::App& app, const std::string& name, uint64_t& out, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name,
          [name, &out](const std::string& text) {
            if (!parse_uint64(text, out))
              throw CLI::ValidationError(name + " needs a non-negative integer, not '" + text + "'");
          },
          help)
      ->type_name("N")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

nlohmann::ordered_json json_number(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json();
}

void print_json(const nlohmann::ordered_json& doc) {
  std::printf("%s\n", doc.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace).c_str());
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
