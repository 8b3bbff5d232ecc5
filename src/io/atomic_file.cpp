#include "io/atomic_file.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/error.h"

namespace mnk::io {
namespace {

std::string reason() { return std::strerror(errno); }

// Writes all of `bytes` to `fd`; false with errno set when the system refuses.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

// The folder part of `path`, for fsync after the rename ("." when there is none).
std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

void write_in_place(const std::string& path, std::string_view bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) throw IoError("cannot open '" + path + "' for writing: " + reason());
  const bool ok = write_all(fd, bytes);
  const std::string why = reason();
  ::close(fd);
  if (!ok) throw IoError("cannot write '" + path + "': " + why);
}

// The temporary files a killed writer of `path` left behind ("<path>.partial-<pid>-<n>" of a
// process that no longer runs) are removed, so that killing and resuming a long build leaves
// nothing but its output. A live process's temporary file is never touched.
void remove_stale_partials(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const std::string prefix = (slash == std::string::npos ? path : path.substr(slash + 1)) + ".partial-";
  const std::string folder = folder_of(path);
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) return;
  while (const dirent* e = ::readdir(dir)) {
    const std::string leaf = e->d_name;
    if (leaf.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = leaf.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789-") != std::string::npos) continue;
    const long pid = std::strtol(rest.substr(0, dash).c_str(), nullptr, 10);
    if (pid <= 0 || pid == ::getpid() || ::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    ::unlink((folder + "/" + leaf).c_str());
  }
  ::closedir(dir);
}

}  // namespace

void check_can_create(const std::string& path) {
  const std::string folder = folder_of(path);
  struct stat st {};
  if (::stat(folder.c_str(), &st) != 0)
    throw IoError("cannot create '" + path + "': its folder '" + folder + "': " + reason());
  if (!S_ISDIR(st.st_mode)) throw IoError("cannot create '" + path + "': '" + folder + "' is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw IoError("cannot create '" + path + "' in '" + folder + "': " + reason());
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
    throw IoError("cannot create '" + path + "': it is a folder");
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    write_in_place(path, bytes);  // renaming over a device would replace the device
    return;
  }
  remove_stale_partials(path);
  // Unique per process and call, so two threads writing different files never share one.
  static std::atomic<unsigned> counter{0};
  const std::string temp = path + ".partial-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw IoError("cannot create '" + path + "' (temporary file " + temp + "): " + reason());
  auto fail = [&](const std::string& what) {
    const std::string why = reason();
    ::close(fd);
    ::unlink(temp.c_str());
    throw IoError("cannot " + what + " '" + path + "': " + why);
  };
  if (!write_all(fd, bytes)) fail("write");
  if (::fsync(fd) != 0) fail("flush to disk");
  if (::close(fd) != 0) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw IoError("cannot write '" + path + "': " + why);
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw IoError("cannot replace '" + path + "': " + why);
  }
  // The rename itself is durable once the folder is flushed; failing that is not an error
  // of this write (some file systems refuse fsync on folders).
  const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

}  // namespace mnk::io
