// The plugin entry of the "box2d" checker.
#include "clutterplan/planning/plugin_abi.hpp"

#include "box2d_checker.hpp"

CLUTTERPLAN_CHECKER_PLUGIN(clutterplan::box2d::Box2dChecker, clutterplan::box2d::kCheckerName,
                           clutterplan::box2d::kCheckerDescription)
