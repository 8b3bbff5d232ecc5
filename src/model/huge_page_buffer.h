// A large, zero-filled, writable heap block for arrays of tens of MB that are written once and
// then only read (a decoded sample basis). It starts on a 2 MiB boundary, spans whole 2 MiB
// pages and is advised MADV_HUGEPAGE, so that with transparent huge pages in "madvise" mode
// (the common default) the kernel backs it with a few huge pages instead of taking a fault
// for every 4 KiB page; filling a fresh 32 MB block otherwise costs ~8,000 page faults, which
// dominated the first open of a model (docs/model-format.md, Performance). Where huge pages are
// unavailable it is an ordinary anonymous mapping.
#pragma once

#include <cstddef>

namespace mnk::model {

class HugePageBuffer {
 public:
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  HugePageBuffer() = default;
  // At least `bytes` bytes (rounded up to whole huge pages), zero-filled; std::bad_alloc when
  // the address space is exhausted.
  explicit HugePageBuffer(std::size_t bytes);
  HugePageBuffer(HugePageBuffer&& other) noexcept;
  HugePageBuffer& operator=(HugePageBuffer&& other) noexcept;
  HugePageBuffer(const HugePageBuffer&) = delete;
  HugePageBuffer& operator=(const HugePageBuffer&) = delete;
  ~HugePageBuffer();

  void* data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }  // the rounded size

 private:
  void release() noexcept;
  void* data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t mapped_ = 0;  // bytes of the underlying mapping (alignment slack included)
  void* base_ = nullptr;    // start of the underlying mapping
};

}  // namespace mnk::model
