#pragma once
// When long work should stop, as OMPL's PlannerTerminationCondition: a predicate the planners
// and primitives call between units of work (a batch of candidates, a step of an evaluation).
// Copies share their state, so a condition handed down stops every holder at once.
#include <functional>
#include <memory>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// When long work should stop: a predicate that planners and primitives call between units of
/// work. Copies share their state.
class CLUTTERPLAN_API TerminationCondition {
 public:
  /// Never true: work runs to completion.
  TerminationCondition();
  /// True once `predicate` is (it is called from several threads at once, so must be safe to).
  explicit TerminationCondition(std::function<bool()> predicate);

  /// True once `seconds` have passed since this call.
  static TerminationCondition after(double seconds);
  /// True once either is.
  static TerminationCondition either(TerminationCondition a, TerminationCondition b);

  /// Whether to stop. Once true, stays true for every copy.
  bool operator()() const;
  /// Makes it true from now on, for every copy.
  void terminate() const;

 private:
  struct State;
  std::shared_ptr<State> state_;
};

}  // namespace clutterplan
