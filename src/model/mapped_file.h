// Read-only bytes of a whole file: memory-mapped where the platform allows it, else read into a
// 64-byte aligned buffer. Either way data() is aligned to at least 64 bytes, so arrays stored at
// 64-byte offsets can be used in place.
//
// A mapped file must not be truncated or rewritten in place while it is open (the writer
// replaces files by rename, which is safe); doing so may raise SIGBUS on access.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace mnk::model {

enum class Backing {
  Auto = 0,  // map when possible, else read
  Map = 1,   // map; IoError when mapping fails
  Read = 2,  // read into memory
};

class FileBytes {
 public:
  FileBytes() = default;
  // Throws IoError naming the path and the system's reason.
  static FileBytes open(const std::string& path, Backing backing, bool prefault);
  // A copy of `bytes` in an aligned buffer (tests and fuzzers).
  static FileBytes copy_of(const void* bytes, std::size_t size);

  FileBytes(FileBytes&& other) noexcept;
  FileBytes& operator=(FileBytes&& other) noexcept;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();

  const unsigned char* data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }
  bool mapped() const noexcept { return mapped_; }

 private:
  void release() noexcept;
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace mnk::model
