// ThreadPool: every task runs exactly once per batch, for many back-to-back batches of every
// size and thread cap, with nesting and concurrent callers (which fall back to running inline).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "common/parallel.hpp"

namespace aclight::detail {
namespace ACLIGHT_TEST_LOCAL {

TEST(ThreadPool, EveryTaskOnceAcrossManyBatches) {
  ThreadPool pool(3);
  ASSERT_EQ(pool.size(), 3u);
  std::vector<std::atomic<int>> hits(64);
  for (int batch = 0; batch < 20000; ++batch) {
    const unsigned tasks = 1 + static_cast<unsigned>(batch % 64);
    const unsigned cap = 1 + static_cast<unsigned>(batch % 4);
    for (unsigned i = 0; i < tasks; ++i) hits[i].store(0);
    pool.run(tasks, cap, [&](unsigned i) { hits[i].fetch_add(1); });
    for (unsigned i = 0; i < tasks; ++i) ASSERT_EQ(hits[i].load(), 1) << batch << " " << i;
  }
}

TEST(ThreadPool, NestedAndConcurrentRunsDoNotDeadlock) {
  ThreadPool pool(2);
  std::atomic<int> total{0};
  auto outer = [&] {
    for (int r = 0; r < 200; ++r) {
      pool.run(8, 2, [&](unsigned) {
        pool.run(4, 2, [&](unsigned) { total.fetch_add(1); });  // nested: runs inline
      });
    }
  };
  std::thread other(outer);
  outer();
  other.join();
  EXPECT_EQ(total.load(), 2 * 200 * 8 * 4);
}

TEST(ThreadPool, SingleThreadPoolRunsOnCaller) {
  ThreadPool pool(1);
  const auto self = std::this_thread::get_id();
  int n = 0;
  pool.run(5, 4, [&](unsigned) {
    EXPECT_EQ(std::this_thread::get_id(), self);
    ++n;
  });
  EXPECT_EQ(n, 5);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight::detail
