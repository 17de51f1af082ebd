#pragma once
// What `clutterplan plan` writes: the JSON report (docs/cli.md, "plan") and the plan file, a
// scene file with a `plan:` section that later commands (the cross-checker) read back.
#include <filesystem>
#include <optional>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/planner.hpp"

namespace clutterplan {

/// `schema_version` of the plan report; 2 added it, `uncertainty_samples` and whole grasps for
/// every feasible candidate (docs/cli.md, "plan").
inline constexpr int kPlanJsonSchemaVersion = 2;
/// `plan.version` of plan files; files without one (written before it existed) read as 1.
inline constexpr int kPlanFileVersion = 1;

/// What planResultToJson adds beyond the plan, and how it lays the text out.
struct JsonOptions {
  bool listCandidates = false;      ///< add every evaluated candidate with its verdict
  int indent = -1;                  ///< < 0: one line
  const GraspCheck* check = nullptr;  ///< add the cross-check of the plan under "check"
};

/// The plan report of `result` for `scene` (docs/cli.md, "plan"), ending in a newline.
CLUTTERPLAN_API std::string planResultToJson(const Scene& scene, const PlanResult& result,
                                             const JsonOptions& options = {});

/// A plan file as read back: the scene and the grasp planned for it.
struct PlanFile {
  Scene scene;          ///< the scene the grasp was planned for
  PlannedAction grasp;  ///< predicted final poses only (paths are not stored)
};

/// The plan file text: the scene (sceneToYaml) followed by the `plan:` section.
CLUTTERPLAN_API std::string planFileToYaml(const Scene& scene, const PlannedAction& grasp);

/// What loadPlanFile and loadPlanFileString return.
struct PlanFileLoadResult {
  std::optional<PlanFile> file;  ///< set only when there is no error
  Diagnostics diagnostics;       ///< errors and warnings, in file order
};

/// Loads a plan file (planFileToYaml's text). Never throws for bad content; I/O failures are
/// diagnostics too.
CLUTTERPLAN_API PlanFileLoadResult loadPlanFile(const std::filesystem::path& file);
/// Loads a plan file from YAML text; `displayName` names it in diagnostics.
CLUTTERPLAN_API PlanFileLoadResult loadPlanFileString(const std::string& yaml,
                                                      const std::string& displayName);

}  // namespace clutterplan
