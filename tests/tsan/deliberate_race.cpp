// Built only under ThreadSanitizer: two ranges of a parallel loop write one counter without
// synchronisation. The test `tsan.detects_a_race_in_a_parallel_loop` expects TSan to report it,
// which shows that the TSan run sees the framework's loops (docs/hardening.md, "Sanitizers").
#include <chrono>
#include <cstdio>
#include <thread>

#include "core/parallel_for.hpp"

int main() {
  long counter = 0;
  // Two ranges, each taking 50 ms, so that each of the two threads takes one.
  clutterplan::detail::ParallelLoop(2).run(2, 1, [&](std::size_t, std::size_t) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    counter += 1;  // the race
  });
  std::printf("%ld\n", counter);
  return 0;
}
