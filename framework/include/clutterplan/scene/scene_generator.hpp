#pragma once
// Random scenes as in the paper's Section III: objects of household sizes placed uniformly at
// random in a rectangle, redrawn when footprints overlap, one of them the target.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// One kind of object the generator draws from (docs/scene-generator.md lists the set).
struct CatalogObject {
  std::string name;
  Shape shape;
  bool canBeTarget;  // fits the PR2 gripper's 9 cm opening with room to spare
};

/// The household object set: boxes, cans, bottles, a mug and a wedge with real sizes.
CLUTTERPLAN_API const std::vector<CatalogObject>& householdCatalog();

struct SceneGeneratorOptions {
  int objects = 6;               // how many objects (the paper: 6)
  double areaX = 0.4;            // placement area, x extent [m] (the paper: 0.4)
  double areaY = 0.5;            // placement area, y extent [m] (the paper: 0.5)
  std::uint64_t seed = 1;        // the same seed gives the same scene on every platform
  bool shelf = false;            // walls on the left, right and back of the area
  int maxAttemptsPerObject = 10000;  // redraws before giving up (InvalidArgument)
  /// Every object's pose estimate uncertain by these standard deviations, planned with
  /// `uncertaintySamples` samples (scene.planner.uncertaintySamples). Placement does not depend
  /// on them: the same seed gives the same poses with or without.
  std::optional<PoseUncertainty> uncertainty;
  int uncertaintySamples = 0;
};

/// A valid scene: no footprints overlap, exactly one target, the area's corner at the origin.
CLUTTERPLAN_API Scene generateScene(const SceneGeneratorOptions& options);

}  // namespace clutterplan
