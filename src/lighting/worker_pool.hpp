// A small fixed pool of std::threads for the batch kernels (issue 2). One process-wide pool,
// created on first use with hardware_concurrency() − 1 workers; the calling thread always does
// a share of the work, so a pool of size 1 has no workers at all.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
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

  // Calls task(i) once for every i in [0, tasks), on at most max_threads threads (the caller
  // included), and returns when every task has finished. The threads take the next task index
  // from a shared counter, and the caller waits for the tasks, not for the workers, so a worker
  // that is descheduled on a busy machine delays at most the task it is running.
  // If the pool is already running a batch (another thread's, or this one's from inside a
  // task) the tasks run on the caller, serially, so concurrent or nested use never deadlocks.
  void run(unsigned tasks, unsigned max_threads, const std::function<void(unsigned)>& task);

 private:
  void worker_loop(unsigned index);
  // Claims the next task of batch `generation`, or returns false when that batch has no task
  // left (or is over).
  bool claim(std::uint32_t generation, unsigned tasks, unsigned& index);
  void finish_one(unsigned tasks);

  std::vector<std::thread> workers_;
  std::mutex run_mutex_;  // one batch at a time
  std::mutex mutex_;      // guards the fields below except the atomics
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(unsigned)>* task_ = nullptr;
  unsigned tasks_ = 0;
  unsigned max_threads_ = 0;
  std::uint32_t generation_ = 0;  // bumped for every batch
  bool stop_ = false;
  // (generation << 32) | next task index: a worker that wakes late cannot claim a task of a
  // newer batch with an older batch's function.
  std::atomic<std::uint64_t> next_{0};
  std::atomic<unsigned> done_{0};  // tasks finished in the current batch
};

}  // namespace aclight::lighting_detail
