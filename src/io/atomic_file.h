// Writing a whole file so that a crash, a full disk or a kill never leaves a file at `path`
// that looks complete but is not: the bytes go to a temporary file beside it, are flushed to
// the disk (fsync), and only then renamed over `path`. On failure the temporary file is
// removed and `path` keeps what it had before.
#pragma once

#include <string>
#include <string_view>

namespace mnk::io {

// IoError naming `path` and the system's reason (EFBIG, ENOSPC, EACCES, ...). A `path` that
// exists and is not a regular file (a device such as /dev/null, a FIFO) is written in place.
void write_file_atomically(const std::string& path, std::string_view bytes);

// For work that writes `path` only at its end (a model build, a population build): IoError
// naming `path` now, rather than after minutes of work, when its folder does not exist, is not
// a folder or cannot be written, or when `path` itself is a folder.
void check_can_create(const std::string& path);

}  // namespace mnk::io
