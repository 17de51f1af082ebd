#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action.hpp"
#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan {

/// A replay's name: its pressure distribution ("center"), or for a mixed replay each moved
/// object's ("center for 'a', periphery for 'b'").
CLUTTERPLAN_API std::string replayLabel(const PressureCheck& replay);

/// A cross-check as a picture (`check --svg`): the scene, the grasp's push, and for every replay
/// each object the plan or the replay moved, where the plan predicted it (dashed) and where the
/// replay put it (solid), in the colour of its pressure distribution, with a red line from one
/// to the other where they disagree; the replays' contacts and disagreements are listed.
CLUTTERPLAN_API std::string renderCheckSvg(const Scene& scene, const PlannedAction& grasp,
                                           const GraspCheck& check);

}  // namespace clutterplan
