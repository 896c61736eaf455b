#pragma once
// One thread that runs jobs in the order given (the animation hands it each frame's pipe
// writes), with at most `depth` jobs outstanding: the renderer draws frame k + 1 while ffmpeg
// takes frame k, and a caller that reuses `depth + 1` frame buffers in turn never draws into
// one still being written. Private to tres::render (src/).
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace tres::render {

class FrameWriter {
 public:
  explicit FrameWriter(std::size_t depth);
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;
  /// Finishes the outstanding jobs (an exception of theirs is dropped: call wait() to see it).
  ~FrameWriter();

  /// Queues `job`; blocks while `depth` jobs are queued or running. Rethrows the exception of
  /// an earlier job, if one threw (later jobs are then skipped).
  void submit(std::function<void()> job);
  /// Returns once every submitted job has run; rethrows the first exception of one.
  void wait();

 private:
  void run();
  std::size_t depth_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> jobs_;
  std::size_t outstanding_ = 0;  // queued + running
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace tres::render
