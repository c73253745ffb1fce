// The one thread fan-out of the library (docs/architecture.md "Threads"): a process-wide pool of
// std::threads and the chunked parallel loop built on it. The batch lighting kernels and the
// whole-world stages both run on it, so a relight never creates threads per call.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace aclight::detail {

// 0 → every hardware thread (at least 1); any other value as given.
inline unsigned resolve_threads(unsigned threads) {
  if (threads != 0) return threads;
  return std::max(1u, std::thread::hardware_concurrency());
}

class ThreadPool {
 public:
  explicit ThreadPool(unsigned threads);  // total, the caller included; at least 1
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  // The process-wide pool, created on first use with one thread per hardware thread.
  static ThreadPool& instance();

  // Threads a run() may use, the caller included.
  unsigned size() const { return workers_count_.load(std::memory_order_acquire) + 1; }

  // Adds workers until size() >= threads (at most kMaxThreads), unless a batch is running.
  // For callers that ask for more threads than the machine has (a measured --threads N).
  void grow_to(unsigned threads);
  static constexpr unsigned kMaxThreads = 256;

  // Calls task(i) once for every i in [0, tasks), on at most max_threads threads (the caller
  // included), and returns when every task has finished. The threads take the next task index
  // from a shared counter, and the caller waits for the tasks, not for the workers, so a worker
  // that is descheduled on a busy machine delays at most the task it is running.
  // If the pool is already running a batch (another thread's, or this one's from inside a
  // task) the tasks run on the caller, serially, so concurrent or nested use never deadlocks.
  // An exception thrown by a task (e.g. std::bad_alloc) is rethrown here once every task of the
  // batch has ended; the first one wins.
  void run(unsigned tasks, unsigned max_threads, const std::function<void(unsigned)>& task);

 private:
  void worker_loop(unsigned index);
  // Claims the next task of batch `generation`, or returns false when that batch has no task
  // left (or is over).
  bool claim(std::uint32_t generation, unsigned tasks, unsigned& index);
  void finish_one(unsigned tasks);
  void add_worker();

  std::vector<std::thread> workers_;  // changed only with run_mutex_ held
  std::atomic<unsigned> workers_count_{0};
  std::mutex run_mutex_;  // one batch at a time
  std::mutex mutex_;      // guards the fields below except the atomics
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(unsigned)>* task_ = nullptr;
  unsigned tasks_ = 0;
  unsigned max_threads_ = 0;
  std::uint32_t generation_ = 0;  // bumped for every batch
  bool stop_ = false;
  std::exception_ptr failure_;  // the first exception of the running batch
  // (generation << 32) | next task index: a worker that wakes late cannot claim a task of a
  // newer batch with an older batch's function.
  std::atomic<std::uint64_t> next_{0};
  std::atomic<unsigned> done_{0};  // tasks finished in the current batch
};

// body(begin, end) over [0, n) in chunks of `chunk`, on `threads` threads (0: every hardware
// thread) of the pool, the calling thread included. report(done) runs on the calling thread
// only: once at the start (0), about every 100 ms between the caller's chunks, and once at the
// end (n). An exception from body is rethrown on the caller after every chunk has ended.
template <class Body, class Report>
void parallel_chunks(std::size_t n, unsigned threads, std::size_t chunk, Body&& body,
                     Report&& report) {
  using Clock = std::chrono::steady_clock;
  report(std::size_t{0});  // the stage starts now (a progress bar measures its rate from here)
  if (n > 0) {
    chunk = std::max<std::size_t>(chunk, 1);
    const unsigned t = resolve_threads(threads);
    ThreadPool& pool = ThreadPool::instance();
    pool.grow_to(t);
    std::atomic<std::size_t> done{0};
    const std::thread::id caller = std::this_thread::get_id();
    Clock::time_point last = Clock::now();
    const auto tasks = static_cast<unsigned>((n + chunk - 1) / chunk);
    pool.run(tasks, t, [&](unsigned i) {
      const std::size_t begin = static_cast<std::size_t>(i) * chunk;
      const std::size_t end = std::min(n, begin + chunk);
      body(begin, end);
      const std::size_t now_done =
          done.fetch_add(end - begin, std::memory_order_relaxed) + (end - begin);
      if (std::this_thread::get_id() == caller) {
        const Clock::time_point now = Clock::now();
        if (now - last >= std::chrono::milliseconds(100)) {
          last = now;
          report(now_done);
        }
      }
    });
  }
  report(n);
}

}  // namespace aclight::detail
