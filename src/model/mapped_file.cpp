#include "model/mapped_file.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <new>
#include <utility>

#include "core/error.h"
#include "model/model_format.h"

#if defined(__unix__) || defined(__APPLE__)
#define MNK_HAVE_MMAP 1
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace mnk::model {

namespace {

// An aligned heap block; its size is rounded up to the alignment (aligned_alloc requires it)
// and never zero, so data() is valid even for an empty file.
unsigned char* alloc_aligned(std::size_t size) {
  const std::size_t rounded = static_cast<std::size_t>(align_up(size == 0 ? 1 : size));
  void* p = std::aligned_alloc(kAlignment, rounded);
  if (!p) throw std::bad_alloc();
  return static_cast<unsigned char*>(p);
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string sys_error() { return std::strerror(errno); }

}  // namespace

FileBytes FileBytes::copy_of(const void* bytes, std::size_t size) {
  FileBytes f;
  unsigned char* p = alloc_aligned(size);
  if (size) std::memcpy(p, bytes, size);
  f.data_ = p;
  f.size_ = size;
  return f;
}

#if MNK_HAVE_MMAP
namespace {

// Closes the descriptor on every path out of FileBytes::open.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

FileBytes FileBytes::open(const std::string& path, Backing backing, bool prefault) {
  Fd file;
  file.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (file.fd < 0) throw IoError("cannot open '" + path + "' for reading: " + sys_error());
  struct stat st;
  if (::fstat(file.fd, &st) != 0) throw IoError("cannot stat '" + path + "': " + sys_error());
  if (!S_ISREG(st.st_mode)) throw IoError("'" + path + "' is not a regular file");
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) return copy_of(nullptr, 0);  // nothing to map; the parser reports the truncation

  if (backing == Backing::Map || (backing == Backing::Auto && !prefault)) {
    int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
    // Eager verification touches every page anyway; populating in one call is cheaper than
    // taking a fault per page.
    if (prefault) flags |= MAP_POPULATE;
#endif
    void* p = ::mmap(nullptr, size, PROT_READ, flags, file.fd, 0);
    if (p != MAP_FAILED) {  // the mapping stays valid after the descriptor is closed
      FileBytes f;
      f.data_ = static_cast<const unsigned char*>(p);
      f.size_ = size;
      f.mapped_ = true;
      return f;
    }
    if (backing == Backing::Map) {
      // No address space left (RLIMIT_AS, ulimit -v) is a memory failure, not a file one.
      if (errno == ENOMEM) throw Error(MNK_ENOMEM, "cannot memory-map '" + path + "': " + sys_error());
      throw IoError("cannot memory-map '" + path + "': " + sys_error());
    }
    // Auto: read it instead.
  }

  FileBytes f;
  try {
    f.read_buffer_ = HugePageBuffer(size);
  } catch (const std::bad_alloc&) {
    throw Error(MNK_ENOMEM, "cannot allocate " + std::to_string(size) + " bytes to read '" + path + "' into");
  }
  auto* p = static_cast<unsigned char*>(f.read_buffer_.data());
  f.data_ = p;  // owned by f from here on, freed on any throw below
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(file.fd, p + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError("error while reading '" + path + "': " + sys_error());
    if (n == 0) break;  // the file shrank while being read: the parser reports the truncation
    got += static_cast<std::size_t>(n);
  }
  f.size_ = got;
  return f;
}
#else
FileBytes FileBytes::open(const std::string& path, Backing backing, bool /*prefault*/) {
  if (backing == Backing::Map) throw IoError("memory mapping is not supported on this platform");
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw IoError("cannot open '" + path + "' for reading: " + sys_error());
  FileBytes f;
  std::string bytes;
  char buf[1 << 16];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, file.get())) > 0) bytes.append(buf, n);
  if (std::ferror(file.get())) throw IoError("error while reading '" + path + "': " + sys_error());
  return copy_of(bytes.data(), bytes.size());
}
#endif

FileBytes::FileBytes(FileBytes&& other) noexcept
    : read_buffer_(std::move(other.read_buffer_)),
      data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, false)) {}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
  if (this != &other) {
    release();
    read_buffer_ = std::move(other.read_buffer_);
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, false);
  }
  return *this;
}

FileBytes::~FileBytes() { release(); }

void FileBytes::release() noexcept {
  if (!data_) return;
#if MNK_HAVE_MMAP
  if (mapped_) {
    ::munmap(const_cast<unsigned char*>(data_), size_);
    data_ = nullptr;
    return;
  }
#endif
  if (read_buffer_.data()) {
    read_buffer_ = HugePageBuffer();
  } else {
    std::free(const_cast<unsigned char*>(data_));
  }
  data_ = nullptr;
}

}  // namespace mnk::model
