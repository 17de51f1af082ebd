#pragma once
// What plan files and task-plan files share (private to the framework): how numbers, poses and
// predicted outcomes are written, and how predicted outcomes are read back.
#include <string>
#include <vector>

#include "clutterplan/planning/action.hpp"
#include "io/yaml_reader.hpp"

namespace clutterplan::detail {

/// The shortest text that reads back as the same double.
std::string yamlNumber(double v);
/// [x, y, yaw_deg].
std::string yamlPose(const Pose2& X);
/// A `predicted:` list, one flow mapping per outcome {name, pressure, final_pose, moved}, each
/// line starting with `indent`.
std::string yamlPredicted(const std::vector<ObjectOutcome>& outcomes, const std::string& indent);

/// Reads a `predicted:` list into `out`; each object must be in `scene` (its initial pose comes
/// from there; unchecked when scene is null, as when the scene itself did not load). False on an
/// error, reported to the context.
bool readPredictedOutcomes(YamlContext& context, const YAML::Node& node, const std::string& path,
                           const Scene* scene, std::vector<ObjectOutcome>& out);

/// Reads the `version:` of a plan or task-plan file: it must be `expected`, else an error says
/// to plan again. False on an error, reported to the context.
bool readFileVersion(YamlContext& context, const YAML::Node& node, const std::string& path,
                     int expected);

}  // namespace clutterplan::detail
