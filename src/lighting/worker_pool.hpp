// A small fixed pool of std::threads for the batch kernels (issue 2). One process-wide pool,
// created on first use with hardware_concurrency() − 1 workers; the calling thread always does
// a share of the work, so a pool of size 1 has no workers at all.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace aclight::lighting_detail {

class WorkerPool {
 public:
  explicit WorkerPool(unsigned threads);  // total, the caller included; at least 1
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  static WorkerPool& instance();

  // Threads a run() may use, the caller included.
  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  // Calls task(i) once for every i in [0, tasks), on up to size() threads, and returns when all
  // have finished. Task i = 0 runs on the calling thread. If the pool is already running a batch
  // (another thread's, or this one's from inside a task) the tasks run on the caller, serially,
  // so concurrent or nested use never deadlocks.
  void run(unsigned tasks, const std::function<void(unsigned)>& task);

 private:
  void worker_loop(unsigned index);

  std::vector<std::thread> workers_;
  std::mutex run_mutex_;  // one batch at a time
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(unsigned)>* task_ = nullptr;
  unsigned tasks_ = 0;
  unsigned pending_ = 0;          // workers that have not finished the current batch
  unsigned long generation_ = 0;  // bumped for every batch
  bool stop_ = false;
};

}  // namespace aclight::lighting_detail
