#pragma once
// The extension point for cross-checkers: a full rigid-body simulation that replays a push (and
// optionally the closing of the fingers) through a whole scene, where objects touch each other
// and the obstacles. Checkers are loaded as plugins of kind "checker" (clutterplan/planning/
// plugin.hpp); the Box2D checker (plugins/box2d_checker) is the first. docs/validation.md says
// how their results are compared with the planner's predictions.
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// One push for a checker to replay (PlanChecker::replay()).
struct ReplayRequest {
  Pose2 X_WH0;                     ///< hand start pose in the world
  double distance = 0.0;           ///< hand travel along the hand's +x [m], ≥ 0
  PressureDistribution pressure = PressureDistribution::kUniform;  ///< support friction model
  /// Each object's own distribution (scene order), where they differ: each object's is its own
  /// unknown (docs/validation.md, "Pressure combinations"). Empty: `pressure` for every object.
  std::vector<PressureDistribution> objectPressures;
  bool stopWhenGraspable = false;  ///< end the push once the target is graspable (grippers)
  bool closeFingers = false;       ///< grippers: close the fingers after the push
  double sampleSpacing = 1e-3;     ///< trajectory resolution in hand travel [m]

  /// The distribution scene.objects[object] rests with.
  PressureDistribution pressureOf(std::size_t object) const {
    return object < objectPressures.size() ? objectPressures[object] : pressure;
  }
};

/// Two bodies that touched: object–object or object–obstacle (the hand touching objects is the
/// point of a push and is counted separately).
struct ReplayContact {
  std::string a;        ///< an object (of two objects, the one first in the scene)
  std::string b;        ///< the object or obstacle it touched
  double travel = 0.0;  ///< hand travel when they first touched [m]
  bool whileClosing = false;  ///< during the closing of the fingers (after the push)
};

/// What a checker's replay of one push simulated.
struct ReplayResult {
  /// Per scene object (scene order): X_WO at hand travel 0, every sample spacing and the end of
  /// the push (before the fingers close).
  std::vector<std::vector<PushSample>> trajectories_W;
  std::vector<Pose2> closed_W;  ///< per object, X_WO after the fingers closed (closeFingers only)
  double travel = 0.0;          ///< hand travel simulated [m]
  std::optional<double> targetGraspableAt;  ///< first travel with the target's COM in the grasp region
  std::optional<bool> targetGrasped;        ///< closeFingers: both fingers rest on the target, COM between them
  std::vector<ReplayContact> contacts;      ///< first touch of each pair, ordered by travel
  std::vector<std::string> handTouched;     ///< objects the hand touched, in order of first touch
  int steps = 0;                            ///< simulation steps taken
};

/// A cross-checker: a full rigid-body simulation that replays a push, and optionally the
/// closing of the fingers, through a whole scene.
class CLUTTERPLAN_API PlanChecker {
 public:
  virtual ~PlanChecker();

  /// Unique name, e.g. "box2d" (`--engine box2d`, `check --checker box2d`).
  virtual std::string name() const = 0;
  /// One sentence for `clutterplan plugins`.
  virtual std::string description() const = 0;
  /// Parameters a scene's `planner.params.<name>` may set (step rate, hand speed…).
  virtual std::vector<ParameterDecl> parameters() const;

  /// Replays one push in a fresh simulation of `scene`. Deterministic: the same inputs give the
  /// same result, bit for bit. Safe to call concurrently (an implementation whose engine has
  /// global state serialises internally). Throws InvalidArgument on a request it cannot simulate
  /// (negative distance, non-finite pose).
  virtual ReplayResult replay(const Scene& scene, const ParameterSet& parameters,
                              const ReplayRequest& request) const = 0;
};

}  // namespace clutterplan
