// The GL worker of `aclight view` (docs/view.md): one thread that owns the FrameSession (the GL
// context is current on the thread that made it), running the frames the connection threads hand
// it one at a time, with a bounded queue.
#pragma once

#ifdef ACLIGHT_HAVE_GL

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <thread>

#include "render_frame.hpp"

namespace aclight::cli {

class GlWorker {
 public:
  static constexpr std::size_t kMaxQueued = 8;

  GlWorker() : thread_([this] { loop(); }) {}
  ~GlWorker() { stop(); }
  GlWorker(const GlWorker&) = delete;
  GlWorker& operator=(const GlWorker&) = delete;

  // Runs job(session) on the worker thread and returns what it returned; nullopt when kMaxQueued
  // jobs are already waiting or the worker has stopped.
  template <class F>
  auto run(F job) -> std::optional<decltype(job(std::declval<FrameSession&>()))> {
    using R = decltype(job(std::declval<FrameSession&>()));
    std::packaged_task<R(FrameSession&)> task(std::move(job));
    std::future<R> done = task.get_future();
    {
      std::lock_guard lock(mutex_);
      if (stopping_ || queue_.size() >= kMaxQueued) return std::nullopt;
      queue_.emplace_back([&task](FrameSession& s) { task(s); });
    }
    wake_.notify_one();
    return done.get();
  }

  // Finishes the queued jobs, then ends the thread (the session, and its GL context, go with it).
  void stop() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void loop() {
    FrameSession session;
    for (;;) {
      std::function<void(FrameSession&)> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
      }
      job(session);
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void(FrameSession&)>> queue_;
  bool stopping_ = false;
  std::thread thread_;  // last: started after the members it uses
};

}  // namespace aclight::cli

#endif  // ACLIGHT_HAVE_GL
