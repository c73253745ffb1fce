// A minimal parallel for over [0, n) for the whole-world stages: workers take chunks from an
// atomic counter; the calling thread reports progress while they run.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace aclight::world_detail {

inline unsigned resolve_threads(unsigned threads) {
  if (threads != 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

// body(begin, end) runs on worker threads; report(done) on the caller, about every 100 ms. The
// caller wakes as soon as the last worker ends, so a short stage is not padded to 100 ms.
template <class Body, class Report>
void parallel_chunks(std::size_t n, unsigned threads, std::size_t chunk, Body&& body,
                     Report&& report) {
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  const unsigned t = resolve_threads(threads);
  std::mutex m;
  std::condition_variable cv;
  unsigned active = t;
  std::exception_ptr failure;
  auto work = [&] {
    for (;;) {
      const std::size_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
      if (begin >= n) break;
      const std::size_t end = std::min(n, begin + chunk);
      try {
        body(begin, end);
      } catch (...) {  // e.g. bad_alloc: rethrown on the caller after the join
        std::lock_guard<std::mutex> lock(m);
        if (!failure) failure = std::current_exception();
      }
      done.fetch_add(end - begin, std::memory_order_relaxed);
    }
    std::lock_guard<std::mutex> lock(m);
    if (--active == 0) cv.notify_one();
  };
  report(std::size_t{0});  // the stage starts now (a progress bar measures its rate from here)
  std::vector<std::thread> pool;
  pool.reserve(t);
  for (unsigned i = 0; i < t; ++i) pool.emplace_back(work);
  {
    std::unique_lock<std::mutex> lock(m);
    while (!cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return active == 0; })) {
      lock.unlock();
      report(done.load(std::memory_order_relaxed));
      lock.lock();
    }
  }
  for (auto& th : pool) th.join();
  if (failure) std::rethrow_exception(failure);
  report(n);
}

}  // namespace aclight::world_detail
