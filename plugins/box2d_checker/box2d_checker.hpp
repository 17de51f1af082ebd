#pragma once
// The "box2d" checker: replayInBox2d behind the PlanChecker interface, with its settings as
// declared parameters (a scene's `planner.params.box2d` may set them).
#include "clutterplan/planning/plan_checker.hpp"

#include "box2d_replay.hpp"

namespace clutterplan::box2d {

inline constexpr const char* kCheckerName = "box2d";
inline constexpr const char* kCheckerDescription =
    "Box2D 2.4.1 rigid-body replay with full object-object contact and ellipsoidal support friction.";

class Box2dChecker final : public PlanChecker {
 public:
  std::string name() const override { return kCheckerName; }
  std::string description() const override { return kCheckerDescription; }
  std::vector<ParameterDecl> parameters() const override;
  ReplayResult replay(const Scene& scene, const ParameterSet& parameters,
                      const ReplayRequest& request) const override;

  /// The settings a parameter set (declared by parameters()) stands for.
  static Box2dSettings settingsFrom(const ParameterSet& parameters);
};

}  // namespace clutterplan::box2d
