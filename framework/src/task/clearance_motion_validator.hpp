#pragma once
// A transit's motion check that gives OMPL's DiscreteMotionValidator answer with fewer state
// checks: where the hand is known to keep more than the clearance, the states that move no
// point of it farther than that excess cannot come closer than the clearance, so they are not
// checked (the distance to everything moves by at most as much as any point of the hand does).
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/MotionValidator.h>

#include "clutterplan/planning/planning_context.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan::detail {

/// How far the hand's footprint reaches from its origin [m] (at least; every part's box corner).
double handReach(const PlanningContext& context);

class ClearanceMotionValidator final : public ompl::base::MotionValidator {
 public:
  /// The states are valid where handIsClear(context, X, clearance, bounds), as the space
  /// information's validity checker says; `reach` is handReach(context).
  ClearanceMotionValidator(const ompl::base::SpaceInformationPtr& si,
                           const PlanningContext& context, double clearance,
                           const WorldRect& bounds, double reach);

  /// The answer of DiscreteMotionValidator::checkMotion(s1, s2): s2 and every state at j / n of
  /// the way (j = 1 … n − 1, n = validSegmentCount) valid; s1 is assumed valid, as there.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// DiscreteMotionValidator's, unchanged.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

 private:
  const PlanningContext& context_;
  double clearance_;
  WorldRect bounds_;
  double reach_;
  ompl::base::DiscreteMotionValidator discrete_;
};

}  // namespace clutterplan::detail
