#pragma once
// The report's one worker loop: the runs, the launch-instant study, the claims' runs and the
// sheets (each drawing thread with its own GL context) share it.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tres::report::detail {

/// Calls work(local, i) for i in [0, n) over `threads` threads, where `local` is what
/// make_local() returned in that thread (made there, once per thread: a GL context must be made
/// in the thread that uses it). The first exception stops the others taking new items and is
/// rethrown here. With one thread everything runs on the calling thread.
template <class MakeLocal, class Work>
void parallel_for_with(int n, int threads, MakeLocal&& make_local, Work&& work) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto fail = [&] {
    const std::lock_guard lock(error_mutex);
    if (!error) error = std::current_exception();
    failed = true;
  };
  auto worker = [&] {
    try {
      auto local = make_local();
      for (int i = next++; i < n && !failed; i = next++) {
        try {
          work(local, i);
        } catch (...) {
          fail();
        }
      }
    } catch (...) {
      fail();
    }
  };
  const int count = std::clamp(threads, 1, std::max(1, n));
  if (count == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < count; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

/// The same without per-thread state: work(i).
template <class Work>
void parallel_for(int n, int threads, Work&& work) {
  parallel_for_with(
      n, threads, [] { return 0; }, [&](int, int i) { work(i); });
}

}  // namespace tres::report::detail
