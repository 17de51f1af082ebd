#pragma once
// The JSON report of a cross-check (`clutterplan check --json`, and under "check" in
// `plan --check --json`); docs/cli.md lists every key.
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/planning/perturbation_check.hpp"

namespace clutterplan {

/// `schema_version` of a standalone check report; 1 added it and renamed first_touch's keys.
inline constexpr int kCheckJsonSchemaVersion = 1;

/// One object: the verdict over every pressure distribution, the contacts of any of them, every
/// object × pressure comparison, and a block per pressure distribution. `indent` < 0: one line.
CLUTTERPLAN_API std::string graspCheckToJson(const GraspCheck& check, int indent = -1);
/// The same, with the perturbed replays (`check --perturb K`) under "perturbed".
CLUTTERPLAN_API std::string graspCheckToJson(const GraspCheck& check,
                                             const PerturbationCheck& perturbed, int indent = -1);

}  // namespace clutterplan
