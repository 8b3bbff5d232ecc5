#include "core/retryable_once.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <new>
#include <thread>
#include <vector>

namespace {

using mnk::RetryableOnce;

TEST(RetryableOnce, ConcurrentFirstUsesBuildOnceAndShareTheValue) {
  RetryableOnce<int> once;
  std::atomic<int> builds{0};
  std::vector<const int*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < seen.size(); ++t)
    threads.emplace_back([&, t] {
      seen[t] = &once.get([&] {
        ++builds;
        return std::make_unique<int>(42);
      });
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(builds.load(), 1);
  for (const int* p : seen) {
    ASSERT_EQ(p, seen[0]);
    EXPECT_EQ(*p, 42);
  }
  EXPECT_TRUE(once.built());
}

TEST(RetryableOnce, AFailedBuildLeavesTheNextCallToTryAgain) {
  RetryableOnce<int> once;
  EXPECT_THROW(once.get([]() -> std::unique_ptr<int> { throw std::bad_alloc(); }), std::bad_alloc);
  EXPECT_FALSE(once.built());
  // From another thread too: the failure released the lock.
  int value = 0;
  std::thread([&] { value = once.get([] { return std::make_unique<int>(7); }); }).join();
  EXPECT_EQ(value, 7);
  EXPECT_EQ(once.get([] { return std::make_unique<int>(8); }), 7);  // built: the build is not called again
}

}  // namespace
