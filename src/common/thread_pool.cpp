// ThreadPool: see common/parallel.hpp. Tasks are handed out from an atomic counter; which thread
// runs which task never changes a result (every task writes its own range).
#include <algorithm>

#include "common/parallel.hpp"

namespace aclight::detail {

namespace {
thread_local bool t_inside_pool_task = false;
}

ThreadPool::ThreadPool(unsigned threads) {
  const unsigned n = std::min(std::max(1u, threads), kMaxThreads);
  workers_.reserve(n - 1);
  for (unsigned w = 1; w < n; ++w) add_worker();
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

ThreadPool& ThreadPool::instance() {
  static ThreadPool pool(std::max(1u, std::thread::hardware_concurrency()));
  return pool;
}

void ThreadPool::add_worker() {
  const auto index = static_cast<unsigned>(workers_.size()) + 1;
  workers_.emplace_back([this, index] { worker_loop(index); });
  workers_count_.store(static_cast<unsigned>(workers_.size()), std::memory_order_release);
}

void ThreadPool::grow_to(unsigned threads) {
  threads = std::min(threads, kMaxThreads);
  if (threads <= size() || t_inside_pool_task) return;
  std::unique_lock<std::mutex> batch(run_mutex_, std::try_to_lock);
  if (!batch.owns_lock()) return;  // a batch is running; it uses the workers there are
  while (size() < threads) add_worker();
}

bool ThreadPool::claim(std::uint32_t generation, unsigned tasks, unsigned& index) {
  std::uint64_t cur = next_.load(std::memory_order_relaxed);
  for (;;) {
    if (static_cast<std::uint32_t>(cur >> 32) != generation) return false;
    const auto i = static_cast<std::uint32_t>(cur);
    if (i >= tasks) return false;
    if (next_.compare_exchange_weak(cur, cur + 1, std::memory_order_acq_rel,
                                    std::memory_order_relaxed)) {
      index = i;
      return true;
    }
  }
}

void ThreadPool::finish_one(unsigned tasks) {
  // The last task of the batch wakes the caller. Taking the mutex orders the notify after the
  // caller's check, so the wake-up cannot be lost.
  if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == tasks) {
    std::lock_guard<std::mutex> lock(mutex_);
    done_cv_.notify_one();
  }
}

void ThreadPool::run(unsigned tasks, unsigned max_threads,
                     const std::function<void(unsigned)>& task) {
  if (tasks == 0) return;
  std::unique_lock<std::mutex> batch(run_mutex_, std::defer_lock);
  if (tasks == 1 || max_threads <= 1 || workers_count_.load(std::memory_order_acquire) == 0 ||
      t_inside_pool_task || !batch.try_lock()) {
    for (unsigned i = 0; i < tasks; ++i) task(i);
    return;
  }
  // Every task runs inside this guard, so an exception never escapes a worker thread.
  const std::function<void(unsigned)> guarded = [&](unsigned i) {
    try {
      task(i);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!failure_) failure_ = std::current_exception();
    }
  };
  std::uint32_t generation;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &guarded;
    tasks_ = tasks;
    max_threads_ = max_threads;
    failure_ = nullptr;
    generation = ++generation_;
    done_.store(0, std::memory_order_relaxed);
    next_.store(static_cast<std::uint64_t>(generation) << 32, std::memory_order_release);
  }
  start_cv_.notify_all();
  t_inside_pool_task = true;
  for (unsigned i; claim(generation, tasks, i);) {
    guarded(i);
    finish_one(tasks);
  }
  t_inside_pool_task = false;
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [&] { return done_.load(std::memory_order_acquire) == tasks; });
  // Retire the batch: a worker that wakes only now finds no task of it to claim.
  next_.store(static_cast<std::uint64_t>(generation + 1) << 32, std::memory_order_release);
  task_ = nullptr;
  if (failure_) {
    std::exception_ptr failure = failure_;
    failure_ = nullptr;
    lock.unlock();
    std::rethrow_exception(failure);
  }
}

void ThreadPool::worker_loop(unsigned index) {
  t_inside_pool_task = true;
  std::uint32_t seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* task;
    unsigned tasks;
    std::uint32_t generation;
    bool take_part;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation = generation_;
      task = task_;
      tasks = tasks_;
      take_part = index < max_threads_ && task != nullptr;
    }
    if (!take_part) continue;
    for (unsigned i; claim(generation, tasks, i);) {
      (*task)(i);
      finish_one(tasks);
    }
  }
}

}  // namespace aclight::detail
