// A value built on first use and then shared by every thread: the first call builds it while the
// others wait, later calls only read. A build that throws (std::bad_alloc under a memory limit,
// a solver failure) leaves nothing behind, and the next call tries again. std::call_once does
// not promise that here: libstdc++'s call_once over pthread_once does not release its flag when
// the function throws under ThreadSanitizer (GCC bug 66146 has the same hang on other targets).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>

namespace mnk {

template <class T>
class RetryableOnce {
 public:
  // The value, built by build() (returning std::unique_ptr<T>) if no call has built it yet.
  template <class Build>
  const T& get(Build&& build) const {
    if (const T* v = ready_.load(std::memory_order_acquire)) return *v;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!value_) {
      value_ = build();
      ready_.store(value_.get(), std::memory_order_release);
    }
    return *value_;
  }
  bool built() const noexcept { return ready_.load(std::memory_order_acquire) != nullptr; }

 private:
  mutable std::mutex mutex_;
  mutable std::unique_ptr<const T> value_;
  mutable std::atomic<const T*> ready_{nullptr};
};

}  // namespace mnk
