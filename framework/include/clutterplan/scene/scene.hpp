#pragma once
// The scene model: a support plane, a hand, movable objects (exactly one is the target), immovable
// obstacles, physics parameters and the planner's search space. Plain typed structs, filled by the
// YAML loader (clutterplan/io/scene_loader.hpp) or by code. SI units: metres and radians.
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/scene/hand.hpp"

namespace clutterplan {

/// Support pressure distribution between an object and the table (paper, Section II-B).
enum class PressureDistribution {
  kUniform,    ///< pressure spread evenly over the footprint
  kPeriphery,  ///< pressure concentrated along the footprint's boundary
  kCenter,     ///< pressure concentrated near the centre of mass
};

/// "uniform", "periphery" or "center", as scene files spell it.
CLUTTERPLAN_API const char* toString(PressureDistribution pressure);
/// Parses "uniform", "periphery" or "center"; nullopt otherwise.
CLUTTERPLAN_API std::optional<PressureDistribution> pressureFromString(const std::string& text);

/// Standard deviations of an object's pose estimate.
struct PoseUncertainty {
  double sigmaX = 0.0;    ///< [m]
  double sigmaY = 0.0;    ///< [m]
  double sigmaYaw = 0.0;  ///< [rad]
};

/// A movable object: its footprint, its pose, and how well that pose is known.
struct CLUTTERPLAN_API SceneObject {
  std::string name;     ///< unique among the scene's objects and obstacles
  Shape shape;          ///< footprint in the object frame, as the planner takes it (see givenShape)
  Pose2 X_WO;           ///< pose of the object frame (origin at the COM) in the world
  bool target = false;  ///< the object to grasp; exactly one per valid scene
  /// Standard deviations of the pose estimate; none for a pose taken as exact. Planned for only
  /// when planner.uncertaintySamples is above 0.
  std::optional<PoseUncertainty> uncertainty;
  std::optional<double> friction;  ///< hand–object friction; overrides physics.hand_object_friction
  /// The footprint as the scene gave it, where `shape` is its enclosing simplification (a
  /// polygon with more vertices than the planner takes: simplifyFootprints). Box2D replays it.
  std::optional<Shape> givenShape;
  /// The footprint as the scene gave it: givenShape if set, else shape.
  const Shape& replayShape() const { return givenShape ? *givenShape : shape; }
};

/// An immovable obstacle (a wall, a shelf side); obstacles may overlap each other.
struct CLUTTERPLAN_API Obstacle {
  std::string name;  ///< unique among the scene's objects and obstacles
  Shape shape;       ///< footprint in the obstacle frame, as the planner takes it (see givenShape)
  Pose2 X_WO;        ///< pose of the obstacle frame in the world
  std::optional<Shape> givenShape;  ///< as SceneObject::givenShape
  /// As SceneObject::replayShape().
  const Shape& replayShape() const { return givenShape ? *givenShape : shape; }
};

/// An axis-aligned rectangle in the world frame [m].
struct WorldRect {
  Vec2 min = Vec2::Zero();  ///< corner with the smallest x and y
  Vec2 max = Vec2::Zero();  ///< corner with the largest x and y
  /// True if p lies inside the rectangle or on its boundary.
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  /// Distance from p (inside) to the nearest edge; negative outside.
  double inset(const Vec2& p) const {
    return std::min({p.x() - min.x(), max.x() - p.x(), p.y() - min.y(), max.y() - p.y()});
  }
};

/// The plane the objects rest on: its friction and where it ends.
struct SupportPlane {
  double friction = 0.5;  ///< object–support friction μ_s; cancels out of quasi-static predictions
  /// Where the support ends, if the scene says: an object whose centre of mass is pushed past
  /// an edge falls off (a table's rim). Unbounded when not given.
  std::optional<WorldRect> extent;
};

/// Friction and support pressure distributions for the push predictions.
struct CLUTTERPLAN_API PhysicsParams {
  double handObjectFriction = 0.6;  ///< μ between hand and objects (the paper's 0.6)
  /// The support pressure distributions every prediction must hold for.
  std::vector<PressureDistribution> pressure = {PressureDistribution::kCenter,
                                                PressureDistribution::kPeriphery};
};

/// An inclusive arithmetic range {from, to, step}.
struct CLUTTERPLAN_API SampleRange {
  double from = 0.0;  ///< first value
  double to = 0.0;    ///< last value, included; at least `from`
  double step = 1.0;  ///< spacing between values, positive
  /// from, from+step, … up to and including `to` (within a tolerance of step·1e-9).
  std::vector<double> values() const;
};

/// A value from a scene's `planner.params` section, kept as written: it is checked against the
/// parameters the named primitive declares once that primitive is loaded.
struct RawParameter {
  std::string text;     ///< the YAML scalar as written
  bool quoted = false;  ///< written in quotes: only a string parameter accepts it
  std::string file;     ///< where it was written, for diagnostics
  int line = 0;         ///< 1-based
  int column = 0;       ///< 1-based
};

/// Where a value was written in a scene file, for diagnostics about it found after loading (by
/// the planner, which knows the plugins); line 0 when it was not read from a file.
struct SourceLocation {
  std::string file;  ///< the scene file
  int line = 0;      ///< 1-based; 0: unknown
  int column = 0;    ///< 1-based
};

/// The task planner's settings, `planner.task` (docs/task-planner.md).
struct CLUTTERPLAN_API TaskSettings {
  int maxActions = 3;         ///< actions in a plan, the final grasp included
  double timeBudgetS = 10.0;  ///< wall-clock budget of one task plan [s]
  /// The primitives the task planner may sequence, by plugin name; grasps among them are tried
  /// in this order.
  std::vector<std::string> primitives = {"clutter_grasp", "push"};
  /// Where the scene wrote `primitives` (the list), and each of its names; unknown (line 0) for
  /// the default list or a scene built in code.
  SourceLocation primitivesAt;
  std::vector<SourceLocation> primitiveAt;  ///< one per name of `primitives`, when read
  /// Where the hand waits before the first action (X_WH); default: defaultRestPose(scene).
  std::optional<Pose2> restPose;
  double transitClearance = 0.005;  ///< distance transits keep from everything [m]
  /// Distance pushed objects keep from everything they did not start within it of, in every
  /// action a later one builds on (TaskRequest::pushClearance) [m].
  double pushClearance = 0.001;
  /// Where a primitive that lifts an object may set it down (`pick_place`); default:
  /// defaultPlaceRegion(scene) (task_defaults.hpp).
  std::optional<WorldRect> placeRegion;
};

/// The planner's search space and settings, the scene's `planner` section.
struct CLUTTERPLAN_API PlannerParams {
  SampleRange approachDeg{0.0, 350.0, 10.0};     ///< approach directions in the world frame [deg]
  SampleRange lateralOffset{-0.06, 0.06, 0.01};  ///< relative to the target's COM [m]
  int uncertaintySamples = 0;                    ///< pose samples per uncertain object
  std::uint64_t seed = 1;                        ///< every random choice flows from it
  std::string primitive = "clutter_grasp";       ///< what `clutterplan plan` runs by default
  /// Per-primitive parameter values: primitive name → parameter name → value as written.
  std::map<std::string, std::map<std::string, RawParameter>> params;
  TaskSettings task;  ///< `planner.task`, for the task planner
};

/// A whole scene, as a scene file describes it (docs/scene-format.md).
struct CLUTTERPLAN_API Scene {
  std::string name;         ///< shown in output; a loaded scene without one is named after its file
  SupportPlane support;     ///< the plane the objects rest on
  Hand hand = Hand::pr2();  ///< the robot hand
  PhysicsParams physics;    ///< friction and pressure distributions
  std::vector<SceneObject> objects;  ///< movable objects, exactly one of them the target
  std::vector<Obstacle> obstacles;   ///< immovable obstacles
  PlannerParams planner;             ///< the planner's search space and settings

  /// The target object (exactly one in a valid scene). Throws InvalidArgument if there is none.
  const SceneObject& target() const;
  /// Its index in `objects`; throws like target().
  std::size_t targetIndex() const;
  /// Hand–object friction for this object: its own, else the scene's.
  double frictionFor(const SceneObject& object) const;
  /// Object by name, nullptr if absent.
  const SceneObject* findObject(const std::string& name) const;
  /// Obstacle by name, nullptr if absent.
  const Obstacle* findObstacle(const std::string& name) const;
};

/// A footprint the planner takes instead of a polygon with more vertices than it holds.
struct PlannedFootprint {
  Shape shape;  ///< a polygon of at most RoundedConvex::kMaxOutlineVertices, containing the given
  double error = 0;  ///< how far it reaches outside the given footprint [m]
};

/// The enclosing simplification of `given` (geometry/enclosing_polygon.hpp), or nullopt when the
/// planner takes `given` as it is.
CLUTTERPLAN_API std::optional<PlannedFootprint> plannedFootprint(const Shape& given);

/// What simplifyFootprints did to one footprint.
struct FootprintSimplification {
  std::string path;                 ///< "objects[2]" or "obstacles[0]"
  std::size_t givenVertices = 0;    ///< vertices of the polygon as given
  std::size_t plannedVertices = 0;  ///< vertices of its simplification
  double error = 0.0;               ///< [m]
};

/// Gives every object and obstacle whose polygon has more vertices than the planner takes its
/// planned footprint: `shape` becomes the simplification, `givenShape` keeps the original (for
/// Box2D and for writing the scene back). The scene loader does this; scenes built in code
/// call it before planning. Footprints simplified already are left alone.
CLUTTERPLAN_API std::vector<FootprintSimplification> simplifyFootprints(Scene& scene);

/// A problem with a scene found by semantic validation (after parsing).
struct SceneProblem {
  std::string path;     ///< key path, e.g. "objects[2]"
  std::string message;  ///< e.g. "footprint overlaps 'can' (penetration 4.1 mm)"
};

/// What validateScene did, for tests that its cost grows with the pairs that can meet.
struct ValidationStats {
  long pairTests = 0;  ///< footprint pairs whose distance was computed (after the broad phase)
};

/// Checks what typed construction cannot: exactly one target, unique names, no overlapping
/// footprints (objects with objects and with obstacles). Returns every problem found. Only
/// footprints whose bounding boxes meet are tested (a grid broad phase), so the cost grows with
/// the pairs that are close, not with the square of the object count.
CLUTTERPLAN_API std::vector<SceneProblem> validateScene(const Scene& scene,
                                                        ValidationStats* stats = nullptr);

}  // namespace clutterplan
