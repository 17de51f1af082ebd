#pragma once
// Checks a scene's `planner.params.<primitive>` values against the parameters that primitive
// declares, with the same located diagnostics as the scene loader.
#include <optional>
#include <string>

#include "clutterplan/core/export.hpp"
#include "clutterplan/io/diagnostics.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// The primitive's parameter set: its declared defaults, overridden by the scene's values.
/// Every problem (undeclared name, wrong type, out of range) is added to `diagnostics` at the
/// value's location; nullopt if there was any.
CLUTTERPLAN_API std::optional<ParameterSet> resolvePrimitiveParameters(
    const Scene& scene, const std::string& primitive, const std::vector<ParameterDecl>& declared,
    Diagnostics& diagnostics);

}  // namespace clutterplan
