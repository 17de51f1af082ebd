#pragma once
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/task/task_planner.hpp"

namespace clutterplan {

/// A task plan over its scene: each step numbered in its own colour, its transit as a dashed
/// path from where the hand was, its push (the hand dashed at the start, solid at the end, the
/// region it sweeps), and the objects it moves at their predicted final poses (each object's
/// first pressure distribution). Without a plan, the closest partial sequence, titled as such.
CLUTTERPLAN_API std::string renderTaskPlanSvg(const Scene& scene, const TaskResult& result);

}  // namespace clutterplan
