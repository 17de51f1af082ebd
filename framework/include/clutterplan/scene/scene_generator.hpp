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
  std::string name;  ///< the kind's name; generated objects are named NAME_INDEX
  Shape shape;       ///< footprint in the object frame (origin at the COM)
  bool canBeTarget;  ///< fits the PR2 gripper's 9 cm opening with room to spare
};

/// The household object set: boxes, cans, bottles, a mug and a wedge with real sizes.
CLUTTERPLAN_API const std::vector<CatalogObject>& householdCatalog();

/// What generateScene draws: how many objects, in what area, from which seed.
struct SceneGeneratorOptions {
  int objects = 6;                   ///< how many objects (the paper: 6)
  double areaX = 0.4;                ///< placement area, x extent [m] (the paper: 0.4)
  double areaY = 0.5;                ///< placement area, y extent [m] (the paper: 0.5)
  std::uint64_t seed = 1;            ///< the same seed gives the same scene on every platform
  bool shelf = false;                ///< walls on the left, right and back of the area
  int maxAttemptsPerObject = 10000;  ///< redraws before giving up (InvalidArgument)
  /// Every object's pose estimate uncertain by these standard deviations, planned with
  /// `uncertaintySamples` samples (scene.planner.uncertaintySamples). Placement does not depend
  /// on them: the same seed gives the same poses with or without.
  std::optional<PoseUncertainty> uncertainty;
  /// The scene's planner.uncertaintySamples, set only when `uncertainty` is.
  int uncertaintySamples = 0;
};

/// A valid scene: no footprints overlap, exactly one target, the area's corner at the origin.
CLUTTERPLAN_API Scene generateScene(const SceneGeneratorOptions& options);

/// Dense shelves in the style of Papallas & Dogar (2020): N cylinders of one radius in a shelf
/// walled on the left, right and back, the target among them at the back.
struct DenseShelfOptions {
  int cylinders = 10;    ///< the target included
  double radius = 0.03;  ///< [m]
  double width = 0.59;   ///< inner extent along x [m]
  double depth = 0.60;   ///< inner extent along y, from the open front at y = 0 [m]
  /// The target's centre lies this close to the back wall, or closer [m].
  double targetBand = 0.15;
  /// The same seed gives the same scene; it is also the scene's planner seed.
  std::uint64_t seed = 1;
  int maxAttemptsPerObject = 10000;  ///< redraws before giving up (InvalidArgument)
  /// planner.task.max_actions: a target at the back of 25 cylinders may need a lane cleared from
  /// the open front, six or seven cylinders one by one (docs/benchmarks.md).
  int maxActions = 8;
};

/// A valid dense shelf: the target placed first, then the others uniformly, redrawn on overlap;
/// approaches from the open front (30–150°).
CLUTTERPLAN_API Scene generateDenseShelf(const DenseShelfOptions& options);

}  // namespace clutterplan
