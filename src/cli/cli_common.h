// Shared pieces of the CLI's subcommands: error reporting and argument helpers.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace cli {

// Exit codes of the manikin tool.
enum Exit { kOk = 0, kFailure = 1, kUsage = 2 };

// Prints "manikin: <context>: <mnk_error_last message>" to stderr and returns kFailure.
int report_failure(const std::string& context);

// Prints "manikin <command>: <message>" and the usage line to stderr; returns kUsage.
int usage_error(const std::string& command, const std::string& message, const std::string& usage);

using Args = std::vector<std::string>;

// A decimal number (all of `s`); false on anything else.
bool parse_double(const std::string& s, double& out);

// `s` as a JSON string literal, quotes included.
std::string json_string(const char* s);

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
