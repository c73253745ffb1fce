// parallel_chunks (common/parallel.hpp): every index exactly once, progress on the calling thread
// only and in order, exceptions back on the caller; and ThreadPool's exception and growth rules.
#include "common/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

namespace aclight::detail {
namespace ACLIGHT_TEST_LOCAL {

TEST(ParallelChunks, EveryIndexOnceAndProgressOnTheCaller) {
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{10000}}) {
    for (const unsigned threads : {1u, 2u, 5u}) {
      std::vector<std::atomic<int>> hits(n);
      const auto caller = std::this_thread::get_id();
      std::vector<std::size_t> reports;
      parallel_chunks(
          n, threads, 7,
          [&](std::size_t b, std::size_t e) {
            ASSERT_LE(e, n);
            ASSERT_LT(b, e);
            for (std::size_t i = b; i < e; ++i) hits[i].fetch_add(1);
          },
          [&](std::size_t done) {
            EXPECT_EQ(std::this_thread::get_id(), caller);
            reports.push_back(done);
          });
      for (std::size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
      ASSERT_GE(reports.size(), 2u);
      EXPECT_EQ(reports.front(), 0u);
      EXPECT_EQ(reports.back(), n);
      for (std::size_t i = 1; i < reports.size(); ++i) EXPECT_LE(reports[i - 1], reports[i]);
    }
  }
}

TEST(ParallelChunks, AnExceptionReachesTheCaller) {
  auto run = [] {
    parallel_chunks(
        1000, 3, 10,
        [](std::size_t b, std::size_t) {
          if (b == 500) throw std::runtime_error("chunk 50");
        },
        [](std::size_t) {});
  };
  EXPECT_THROW(run(), std::runtime_error);
  // The pool is usable afterwards.
  std::atomic<int> total{0};
  parallel_chunks(
      100, 3, 1, [&](std::size_t, std::size_t) { total.fetch_add(1); }, [](std::size_t) {});
  EXPECT_EQ(total.load(), 100);
}

TEST(ThreadPool, ExceptionIsRethrownAfterTheWholeBatch) {
  ThreadPool pool(3);
  std::atomic<int> ran{0};
  EXPECT_THROW(pool.run(64, 3,
                        [&](unsigned i) {
                          ran.fetch_add(1);
                          if (i % 16 == 3) throw std::logic_error("task");
                        }),
               std::logic_error);
  EXPECT_EQ(ran.load(), 64);  // the other tasks still ran
}

TEST(ThreadPool, GrowsOnRequestOnly) {
  ThreadPool pool(1);
  EXPECT_EQ(pool.size(), 1u);
  pool.run(4, 4, [](unsigned) {});
  EXPECT_EQ(pool.size(), 1u);  // run() never adds threads
  pool.grow_to(3);
  EXPECT_EQ(pool.size(), 3u);
  std::vector<std::atomic<int>> hits(50);
  pool.run(50, 3, [&](unsigned i) { hits[i].fetch_add(1); });
  for (auto& h : hits) EXPECT_EQ(h.load(), 1);
}

}  // namespace ACLIGHT_TEST_LOCAL
}  // namespace aclight::detail
