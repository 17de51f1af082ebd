// Built only under ThreadSanitizer: two ranges of a parallel loop write one counter without
// synchronisation. The test `tsan.detects_a_race_in_a_parallel_loop` expects TSan to report it,
// which shows that the TSan run sees the framework's loops (docs/hardening.md, "Sanitizers").
#include <atomic>
#include <cstdio>
#include <thread>

#include "core/parallel_for.hpp"

int main() {
  long counter = 0;
  // Two ranges of one index each; each waits for the other to start (a relaxed counter, which
  // orders nothing), so that the two threads take one each and both write the counter.
  std::atomic<int> started{0};
  clutterplan::detail::ParallelLoop(2).run(2, 1, [&](std::size_t, std::size_t) {
    started.fetch_add(1, std::memory_order_relaxed);
    while (started.load(std::memory_order_relaxed) < 2) std::this_thread::yield();
    counter += 1;  // the race
  });
  std::printf("%ld\n", counter);
  return 0;
}
