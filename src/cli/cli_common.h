// Shared pieces of the CLI's subcommands: error reporting and argument helpers.
#pragma once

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

}  // namespace cli
