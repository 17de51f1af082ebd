#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/planner.hpp"

namespace clutterplan {

/// Colour of a rejection reason code in plan pictures.
CLUTTERPLAN_API const char* reasonColour(const std::string& reasonCode);

/// The arrow that stands for an evaluated candidate in plan pictures and the viewer's rejection
/// map: from the hand's start (or 6 cm back along the approach where there is none) to the
/// target's near side at the candidate's lateral offset [m, world frame].
struct CandidateArrow {
  Vec2 tail;  ///< the hand's start, or 6 cm back from `tip` along the approach
  Vec2 tip;   ///< the target's near side at the candidate's lateral offset
};
/// The arrow of one evaluated candidate of `scene`.
CLUTTERPLAN_API CandidateArrow candidateArrow(const Scene& scene, const ActionOutcome& evaluation);

/// The scene, the chosen grasp (hand at the start, dashed, and where it closes, solid; the swept
/// path), the predicted paths and final poses of moved objects, and every other evaluated
/// candidate as a faint arrow along its approach, coloured by its rejection reason — so the
/// picture explains a failure as well as a success.
CLUTTERPLAN_API std::string renderPlanSvg(const Scene& scene, const PlanResult& result);

}  // namespace clutterplan
