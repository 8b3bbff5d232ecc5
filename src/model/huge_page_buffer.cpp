#include "model/huge_page_buffer.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#if defined(__unix__) || defined(__APPLE__)
#define MNK_HAVE_MMAP 1
#include <sys/mman.h>
#endif

namespace mnk::model {

namespace {

std::size_t round_up(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

}  // namespace

HugePageBuffer::HugePageBuffer(std::size_t bytes) {
  if (bytes == 0) return;
  if (bytes > SIZE_MAX - 2 * kHugePage) throw std::bad_alloc();
  size_ = round_up(bytes, kHugePage);
#if MNK_HAVE_MMAP
  // mmap aligns to 4 KiB only: map one huge page more and use the aligned part. The slack is
  // address space, never touched, so it costs no memory.
  mapped_ = size_ + kHugePage;
  void* p = ::mmap(nullptr, mapped_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  base_ = p;
  const auto at = reinterpret_cast<std::uintptr_t>(p);
  data_ = reinterpret_cast<void*>(round_up(static_cast<std::size_t>(at), kHugePage));
#ifdef MADV_HUGEPAGE
  // Advice only: without transparent huge pages the kernel ignores it (EINVAL), which is fine.
  ::madvise(data_, size_, MADV_HUGEPAGE);
#endif
#else
  void* p = std::aligned_alloc(kHugePage, size_);
  if (!p) throw std::bad_alloc();
  std::memset(p, 0, size_);
  base_ = data_ = p;
#endif
}

HugePageBuffer::HugePageBuffer(HugePageBuffer&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)),
      size_(std::exchange(other.size_, 0)),
      mapped_(std::exchange(other.mapped_, 0)),
      base_(std::exchange(other.base_, nullptr)) {}

HugePageBuffer& HugePageBuffer::operator=(HugePageBuffer&& other) noexcept {
  if (this != &other) {
    release();
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, 0);
    base_ = std::exchange(other.base_, nullptr);
  }
  return *this;
}

HugePageBuffer::~HugePageBuffer() { release(); }

void HugePageBuffer::release() noexcept {
  if (!base_) return;
#if MNK_HAVE_MMAP
  ::munmap(base_, mapped_);
#else
  std::free(base_);
#endif
  base_ = data_ = nullptr;
  size_ = mapped_ = 0;
}

}  // namespace mnk::model
