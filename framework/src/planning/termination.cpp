#include "clutterplan/planning/termination.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

struct TerminationCondition::State {
  std::function<bool()> predicate;
  std::atomic<bool> stopped{false};
};

TerminationCondition::TerminationCondition() : state_(std::make_shared<State>()) {}

TerminationCondition::TerminationCondition(std::function<bool()> predicate)
    : state_(std::make_shared<State>()) {
  state_->predicate = std::move(predicate);
}

TerminationCondition TerminationCondition::after(double seconds) {
  if (!(seconds >= 0.0)) {
    throw InvalidArgument("a time budget must be a number of seconds >= 0");
  }
  // Beyond a year is never in practice, and keeps the clock arithmetic from overflowing.
  const double capped = std::min(seconds, 3.2e7);
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(capped));
  return TerminationCondition([deadline] { return std::chrono::steady_clock::now() >= deadline; });
}

TerminationCondition TerminationCondition::either(TerminationCondition a, TerminationCondition b) {
  return TerminationCondition([a = std::move(a), b = std::move(b)] { return a() || b(); });
}

bool TerminationCondition::operator()() const {
  if (state_->stopped.load(std::memory_order_relaxed)) return true;
  if (state_->predicate && state_->predicate()) {
    state_->stopped.store(true, std::memory_order_relaxed);
    return true;
  }
  return false;
}

void TerminationCondition::terminate() const {
  state_->stopped.store(true, std::memory_order_relaxed);
}

}  // namespace clutterplan
