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

FileBytes FileBytes::open(const std::string& path, Backing backing, bool prefault) {
#if MNK_HAVE_MMAP
  if (backing != Backing::Read) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw IoError("cannot open '" + path + "' for reading: " + sys_error());
    struct stat st;
    if (::fstat(fd, &st) != 0) {
      const std::string why = sys_error();
      ::close(fd);
      throw IoError("cannot stat '" + path + "': " + why);
    }
    if (!S_ISREG(st.st_mode)) {
      ::close(fd);
      throw IoError("'" + path + "' is not a regular file");
    }
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size == 0) {  // nothing to map; an empty buffer lets the parser report the truncation
      ::close(fd);
      return copy_of(nullptr, 0);
    }
    int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
    // Eager verification touches every page anyway; populating in one call is cheaper than
    // taking a fault per page.
    if (prefault) flags |= MAP_POPULATE;
#endif
    void* p = ::mmap(nullptr, size, PROT_READ, flags, fd, 0);
    const std::string why = p == MAP_FAILED ? sys_error() : std::string();
    ::close(fd);  // the mapping keeps the file alive
    if (p != MAP_FAILED) {
      FileBytes f;
      f.data_ = static_cast<const unsigned char*>(p);
      f.size_ = size;
      f.mapped_ = true;
      return f;
    }
    if (backing == Backing::Map) throw IoError("cannot memory-map '" + path + "': " + why);
    // Auto: fall through to reading.
  }
#else
  if (backing == Backing::Map) throw IoError("memory mapping is not supported on this platform");
#endif
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw IoError("cannot open '" + path + "' for reading: " + sys_error());
  if (std::fseek(file.get(), 0, SEEK_END) != 0) throw IoError("cannot seek in '" + path + "': " + sys_error());
  const long end = std::ftell(file.get());
  if (end < 0) throw IoError("cannot tell the size of '" + path + "': " + sys_error());
  std::rewind(file.get());
  FileBytes f;
  unsigned char* p = alloc_aligned(static_cast<std::size_t>(end));
  f.data_ = p;  // owned by f from here on, freed on any throw below
  const std::size_t got = std::fread(p, 1, static_cast<std::size_t>(end), file.get());
  if (got != static_cast<std::size_t>(end))
    throw IoError("error while reading '" + path + "': read " + std::to_string(got) + " of " +
                  std::to_string(end) + " bytes" + (std::ferror(file.get()) ? ": " + sys_error() : std::string()));
  f.size_ = got;
  return f;
}

FileBytes::FileBytes(FileBytes&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, false)) {}

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
  if (this != &other) {
    release();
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
  std::free(const_cast<unsigned char*>(data_));
  data_ = nullptr;
}

}  // namespace mnk::model
