#pragma once
// The JSON value of a cross-check, shared by check_json.cpp and plan_output.cpp.
#include <nlohmann/json.hpp>

#include "clutterplan/planning/grasp_check.hpp"

namespace clutterplan::detail {

nlohmann::ordered_json checkJsonValue(const GraspCheck& check);
/// [x, y, yaw_deg], the yaw rounded to 1e-9 degrees.
nlohmann::ordered_json poseJsonValue(const Pose2& X_WO);

}  // namespace clutterplan::detail
