#pragma once
// The one worker pool: the report's runs, the launch-instant study, the claims' runs and the
// sheets (each drawing thread with its own GL context), and a sweep's chunks share it. Items
// are taken in index order from one counter, so what an item computes never depends on the
// thread count; only the order in which items finish does.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace tres {
namespace detail {

/// No watcher: parallel_for_with's calling thread may take a share of the work.
struct NoWatch {
  void operator()() const {}
};

template <bool kWatched, class MakeLocal, class Work, class Watch>
void run_pool(int n, int threads, MakeLocal& make_local, Work& work, std::chrono::milliseconds every, Watch& watch) {
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex mu;
  std::condition_variable finished;
  const int count = std::clamp(threads, 1, std::max(1, n));
  int active = count;
  auto fail = [&] {
    const std::lock_guard lock(mu);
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
    const std::lock_guard lock(mu);
    --active;
    finished.notify_all();
  };
  if (!kWatched && count == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(count));
    for (int t = 0; t < count; ++t) pool.emplace_back(worker);
    if constexpr (kWatched) {
      std::unique_lock lock(mu);
      while (active > 0) {
        finished.wait_for(lock, every, [&] { return active == 0; });
        lock.unlock();  // the watcher may take its time; the workers must not wait for it
        watch();
        lock.lock();
      }
    }
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace detail

/// Calls work(local, i) for i in [0, n) over `threads` threads (at most n), where `local` is
/// what make_local() returned in that thread (made there, once per thread: a drawer's GL
/// context is bound to the thread that draws with it). The first exception stops the others taking new items and
/// is rethrown here. With one thread everything runs on the calling thread.
template <class MakeLocal, class Work>
void parallel_for_with(int n, int threads, MakeLocal&& make_local, Work&& work) {
  detail::NoWatch none;
  detail::run_pool<false>(n, threads, make_local, work, std::chrono::milliseconds(0), none);
}

/// The same without per-thread state: work(i).
template <class Work>
void parallel_for(int n, int threads, Work&& work) {
  parallel_for_with(
      n, threads, [] { return 0; }, [&](int, int i) { work(i); });
}

/// parallel_for_with whose calling thread only watches: the work runs on worker threads (one at
/// least) while the caller calls watch() about every `every` and once after the last worker is
/// done (a progress line). An exception from watch() is a bug in it and ends the process.
template <class MakeLocal, class Work, class Watch>
void parallel_for_watched(int n, int threads, MakeLocal&& make_local, Work&& work, std::chrono::milliseconds every,
                          Watch&& watch) {
  detail::run_pool<true>(n, threads, make_local, work, every, watch);
}

}  // namespace tres
