// The tool's reports (summary.csv, people.csv, JSON reports): written whole, through the
// library's atomic writer, so that a kill, a full disk or an unwritable folder leaves the old
// file or none at the path, never a torn one that reads as complete.
#pragma once

#include <string>

namespace cli {

// Writes `text` to `path`. On failure prints "manikin: <why, naming the path>" to stderr and
// returns false; `path` then holds what it held before.
bool write_report(const std::string& path, const std::string& text);

}  // namespace cli
