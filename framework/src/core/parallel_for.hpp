#pragma once
// The framework's one parallel loop: body(begin, end) over ranges covering [0, n), on up to
// `threads` threads, returning once every range is done (and rethrowing the first exception one
// threw). Callers write each result into its own slot, so results do not depend on the thread
// count.
//
// It runs on TBB (a task arena of `threads`), except under ThreadSanitizer: Debian's TBB is not
// instrumented, so TSan cannot see its synchronisation and reports every hand-off between its
// workers as a race; suppressing those would hide every race between our own ranges too. There
// the same ranges run on plain std::threads, which TSan understands (docs/hardening.md).
#include <algorithm>
#include <cstddef>

#if defined(__SANITIZE_THREAD__)
#define CLUTTERPLAN_THREAD_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CLUTTERPLAN_THREAD_SANITIZER 1
#endif
#endif

#ifdef CLUTTERPLAN_THREAD_SANITIZER
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>
#else
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace clutterplan::detail {

/// Runs loops on up to `threads` threads; keep one for many loops (it holds TBB's task arena).
class ParallelLoop {
 public:
  explicit ParallelLoop(int threads)
      : threads_(std::max(threads, 1))
#ifndef CLUTTERPLAN_THREAD_SANITIZER
        ,
        arena_(threads_)
#endif
  {
  }

  /// body(begin, end) over disjoint ranges covering [0, n), split down to about `grain` indices
  /// (≥ 1); on one thread, one call for the whole range.
  template <class Body>
  void run(std::size_t n, std::size_t grain, const Body& body) {
    grain = std::max<std::size_t>(grain, 1);
    if (n == 0) return;
    if (threads_ == 1 || n <= grain) {
      body(std::size_t{0}, n);
      return;
    }
#ifdef CLUTTERPLAN_THREAD_SANITIZER
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&] {
      for (std::size_t begin = next.fetch_add(grain); begin < n; begin = next.fetch_add(grain)) {
        try {
          body(begin, std::min(n, begin + grain));
        } catch (...) {
          const std::lock_guard lock(failureMutex);
          if (!failure) failure = std::current_exception();
          next.store(n);  // no new ranges, as TBB cancels the loop
        }
      }
    };
    const std::size_t ranges = (n + grain - 1) / grain;
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < std::min(static_cast<std::size_t>(threads_), ranges); ++t) {
      try {
        pool.emplace_back(worker);
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the ones running (and this one) do all the ranges
      }
    }
    worker();
    for (std::thread& thread : pool) thread.join();
    if (failure) std::rethrow_exception(failure);
#else
    arena_.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, n, grain),
          [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
    });
#endif
  }

 private:
  int threads_;
#ifndef CLUTTERPLAN_THREAD_SANITIZER
  tbb::task_arena arena_;
#endif
};

}  // namespace clutterplan::detail
