// The framework's parallel loop (core/parallel_for.hpp): every index exactly once, on any number
// of threads, the first exception rethrown, one call on one thread.
#include "core/parallel_for.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace clutterplan {
namespace {

TEST(ParallelLoop, VisitsEveryIndexOnceOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3}) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
      for (std::size_t grain : {std::size_t{1}, std::size_t{4}}) {
        std::vector<std::atomic<int>> visits(n);
        detail::ParallelLoop loop(threads);
        loop.run(n, grain, [&](std::size_t begin, std::size_t end) {
          ASSERT_LT(begin, end);
          ASSERT_LE(end, n);
          for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
        for (std::size_t i = 0; i < n; ++i) {
          EXPECT_EQ(visits[i].load(), 1) << threads << " threads, n = " << n << ", i = " << i;
        }
      }
    }
  }
}

TEST(ParallelLoop, OneThreadIsOneCallForTheWholeRange) {
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  detail::ParallelLoop(1).run(
      100, 4, [&](std::size_t begin, std::size_t end) { calls.emplace_back(begin, end); });
  ASSERT_EQ(calls.size(), 1u);
  EXPECT_EQ(calls[0], std::make_pair(std::size_t{0}, std::size_t{100}));
}

TEST(ParallelLoop, RethrowsWhatABodyThrew) {
  detail::ParallelLoop loop(2);
  EXPECT_THROW(loop.run(100, 1,
                        [](std::size_t begin, std::size_t) {
                          if (begin == 37) throw std::runtime_error("index 37");
                        }),
               std::runtime_error);
  // And the loop is usable again afterwards.
  std::atomic<int> count{0};
  loop.run(10, 1,
           [&](std::size_t begin, std::size_t end) { count += static_cast<int>(end - begin); });
  EXPECT_EQ(count.load(), 10);
}

}  // namespace
}  // namespace clutterplan
