// Read-only bytes of a whole file: memory-mapped where the platform allows it, else read into a
// 64-byte aligned buffer (huge pages for a file, model/huge_page_buffer.h). Either way data() is
// aligned to at least 64 bytes, so arrays stored at 64-byte offsets can be used in place.
//
// A mapped file must not be truncated or rewritten in place while it is open (the writer
// replaces files by rename, which is safe); doing so may raise SIGBUS on access.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "model/huge_page_buffer.h"

namespace mnk::model {

enum class Backing {
  // Read when every byte is hashed at open anyway (`prefault`), else map; read when mapping
  // fails. Reading into huge pages is the cheaper way to touch every byte: a fresh process
  // pays for every 4 KiB page of a map the first time it reads it, about 3 us a page on the
  // virtual machines measured (docs/model-format.md, Performance), and hashing the default
  // model through a map took 19 ms of CPU against 11 ms to read it and hash it.
  Auto = 0,
  Map = 1,   // map; IoError when mapping fails
  Read = 2,  // read into memory
};

class FileBytes {
 public:
  FileBytes() = default;
  // Throws IoError naming the path and the system's reason.
  // `prefault`: every byte will be read right away (the checksums verified at open).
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
  HugePageBuffer read_buffer_;  // holds data_ when a file was read
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace mnk::model
