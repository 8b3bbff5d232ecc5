// A private temporary directory that removes itself (and everything in it) when it goes out of
// scope, so a failed external run leaves nothing behind.
#pragma once

#include <string>

namespace mnk {

class TempDir {
 public:
  // Creates "<$TMPDIR or /tmp>/manikin-<prefix>-XXXXXX" with mode 0700; IoError when it cannot.
  explicit TempDir(const std::string& prefix);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  // path() + "/" + name
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace mnk
