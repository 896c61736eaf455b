#pragma once
// One thread that writes what a drawing thread has drawn, so that the PNG encoding of one figure
// (deflate is about a third of a sheet's time, docs/performance.md "Report") runs while the next
// figure is laid out and rasterised. The queue holds at most `max_pending` jobs: a drawn sheet
// is a 15 MB image, and a drawer that ran ahead would only grow the heap with fresh pages.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace tres::report::detail {

class BackgroundWriter {
 public:
  explicit BackgroundWriter(std::size_t max_pending = 1) : max_pending_(max_pending) {}
  BackgroundWriter(const BackgroundWriter&) = delete;
  BackgroundWriter& operator=(const BackgroundWriter&) = delete;
  /// Waits for the queued jobs; an error of theirs not yet collected by flush() is dropped (a
  /// destructor must not throw: the report's stages call flush() before they count a figure).
  ~BackgroundWriter() {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }

  /// Queues `job` (run on the writer thread, in order), waiting while the queue is full. Throws
  /// the error of an earlier job, if one failed: the caller stops drawing at once.
  void post(std::function<void()> job) {
    std::unique_lock lock(mutex_);
    if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
    room_.wait(lock, [&] { return queue_.size() < max_pending_ || error_; });
    rethrow_locked();
    queue_.push_back(std::move(job));
    wake_.notify_all();
  }

  /// Waits until every queued job has run; throws the first error of any of them.
  void flush() {
    std::unique_lock lock(mutex_);
    room_.wait(lock, [&] { return (queue_.empty() && !busy_) || error_; });
    rethrow_locked();
  }

 private:
  void rethrow_locked() {
    if (!error_) return;
    const std::exception_ptr e = error_;
    error_ = nullptr;
    queue_.clear();
    std::rethrow_exception(e);
  }

  void loop() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      std::function<void()> job = std::move(queue_.front());
      queue_.pop_front();
      busy_ = true;
      lock.unlock();
      std::exception_ptr failed;
      try {
        job();
      } catch (...) {
        failed = std::current_exception();
      }
      lock.lock();
      busy_ = false;
      if (failed && !error_) error_ = failed;
      if (error_) queue_.clear();  // the caller hears of it at its next post() or flush()
      room_.notify_all();
    }
  }

  const std::size_t max_pending_;
  std::mutex mutex_;
  std::condition_variable wake_, room_;
  std::deque<std::function<void()>> queue_;
  std::exception_ptr error_;
  bool busy_ = false;
  bool stop_ = false;
  std::thread thread_;  // last: started (on first post) once the members above exist
};

}  // namespace tres::report::detail
