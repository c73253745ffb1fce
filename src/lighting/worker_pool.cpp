// WorkerPool: see worker_pool.hpp. Worker w (1-based) runs tasks w, w + size(), ... of a batch;
// the caller runs tasks 0, size(), ... . Static striding keeps the split deterministic (the
// results never depend on it anyway: every task writes its own range).
#include "lighting/worker_pool.hpp"

#include <algorithm>

namespace aclight::lighting_detail {

namespace {
thread_local bool t_inside_pool_task = false;
}

WorkerPool::WorkerPool(unsigned threads) {
  const unsigned n = std::max(1u, threads);
  workers_.reserve(n - 1);
  for (unsigned w = 1; w < n; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

WorkerPool& WorkerPool::instance() {
  static WorkerPool pool(std::max(1u, std::thread::hardware_concurrency()));
  return pool;
}

void WorkerPool::run(unsigned tasks, const std::function<void(unsigned)>& task) {
  if (tasks == 0) return;
  std::unique_lock<std::mutex> batch(run_mutex_, std::defer_lock);
  if (tasks == 1 || workers_.empty() || t_inside_pool_task || !batch.try_lock()) {
    for (unsigned i = 0; i < tasks; ++i) task(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    task_ = &task;
    tasks_ = tasks;
    pending_ = static_cast<unsigned>(workers_.size());
    ++generation_;
  }
  start_cv_.notify_all();
  t_inside_pool_task = true;
  for (unsigned i = 0; i < tasks; i += size()) task(i);
  t_inside_pool_task = false;
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
  task_ = nullptr;
}

void WorkerPool::worker_loop(unsigned index) {
  t_inside_pool_task = true;
  unsigned long seen = 0;
  for (;;) {
    const std::function<void(unsigned)>* task;
    unsigned tasks;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      task = task_;
      tasks = tasks_;
    }
    for (unsigned i = index; i < tasks; i += size()) (*task)(i);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

}  // namespace aclight::lighting_detail
