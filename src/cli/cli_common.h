// Shared pieces of the CLI's subcommands: option parsing (CLI11), error reporting, progress.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "manikin/model.h"

namespace cli {

// Exit codes of the manikin tool.
enum Exit { kOk = 0, kFailure = 1, kUsage = 2 };

// Prints "manikin: <context>: <mnk_error_last message>" to stderr and returns kFailure.
int report_failure(const std::string& context);

// Prints "manikin <command>: <message>" and where the options are described to stderr; returns kUsage.
int usage_error(const std::string& command, const std::string& message);

using Args = std::vector<std::string>;

// A command's options parser: CLI::App named "manikin <command>", with -h/--help.
CLI::App command_app(const std::string& command, const std::string& description);

// Parses `args` with `app`. Returns nothing when the command should go on, or the exit code to
// return: kOk after printing --help to stdout, kUsage after printing a parse error to stderr.
std::optional<int> parse_options(CLI::App& app, const Args& args);

// Options whose text is read exactly, all of it, and refused with a message naming the option and
// the text: a decimal number (strtod, as the library's readers), a decimal count in [min, max]
// (no signs, octal or hex as CLI11's own integer conversion would accept). Given twice, the
// last value counts (`manikin build ... --neighbors 8 ... --neighbors 2`), as for choices.
CLI::Option* add_number(CLI::App& app, const std::string& name, double& out, const std::string& help);
CLI::Option* add_count(CLI::App& app, const std::string& name, uint32_t& out, const std::string& help,
                       uint32_t min = 0, uint32_t max = UINT32_MAX);
CLI::Option* add_count(CLI::App& app, const std::string& name, uint64_t& out, const std::string& help);

// An option naming one of a few choices ("--kind mds|lb"), stored as its value.
template <typename T>
CLI::Option* add_choice(CLI::App& app, const std::string& name, T& out, std::vector<std::pair<std::string, T>> choices,
                        const std::string& help) {
  std::string names;
  for (std::size_t k = 0; k < choices.size(); ++k)
    names += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + choices[k].first;
  auto* opt = app.add_option_function<std::string>(
      name,
      [name, names, choices, &out](const std::string& text) {
        for (const auto& [key, value] : choices)
          if (text == key) {
            out = value;
            return;
          }
        throw CLI::ValidationError(name + " must be " + names + ", not '" + text + "'");
      },
      help);
  std::string type;
  for (const auto& c : choices) type += (type.empty() ? "" : "|") + c.first;
  opt->type_name(type)->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  return opt;
}

// `manikin model-info`'s report (also `manikin info MODEL.mnk`): verifies the model file and
// prints what it holds, its format version, sections and provenance. kFailure when it does not verify.
int print_model_info(const std::string& path, const mnk_model_options& options);

// A decimal number (all of `s`); false on anything else.
bool parse_double(const std::string& s, double& out);

// A number for JSON output: null when not finite (NaN: not measured, not requested).
nlohmann::ordered_json json_number(double v);

// Prints a JSON document to stdout, indented by 2, with a final newline; bytes that are not
// UTF-8 (a Latin-1 file name) are replaced, not refused.
void print_json(const nlohmann::ordered_json& doc);

// A decimal count that fits in 32 (or 64) bits; false on anything else.
bool parse_uint(const std::string& s, uint32_t& out);
bool parse_uint64(const std::string& s, uint64_t& out);

// A one-line progress bar on stderr with the stage, the rate and the remaining time of this run;
// pass draw_progress as the mnk_progress_cb and the bar as its payload. A new stage starts a
// new line (and a new rate); end_progress closes a line a stage left unfinished.
struct ProgressBar {
  std::string unit = "subjects";  // what is counted, for the rate
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  uint64_t first = UINT64_MAX;  // done count at the first call of the stage (work skipped on a resume)
  std::string stage;            // the stage being drawn
  bool open = false;            // a line is drawn without its newline
};
int draw_progress(const char* stage, uint64_t done, uint64_t total, void* payload);
void end_progress(ProgressBar& bar);

}  // namespace cli
