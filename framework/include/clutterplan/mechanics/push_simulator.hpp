#pragma once
// Quasi-static simulation of one object pushed in isolation by a hand moving in a straight line
// along its +x axis (the paper's object trajectories, Section II-A). See docs/physics.md.
#include <cmath>
#include <optional>
#include <vector>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/geometry/shape.hpp"
#include "clutterplan/mechanics/hand_contacts.hpp"
#include "clutterplan/scene/hand.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// Overlap beyond this (after a step) is removed by translating the object out along the contact
/// normal; smaller overlap is left to the velocity-level correction of the next step [m].
inline constexpr double kPenetrationTolerance = 1e-4;
/// The most an object may turn within one integration step [rad] (1°): a step in which it would
/// turn more (a small limit surface spins an object about its centre of mass) is integrated in
/// parts, so that its corners follow their arcs and no contact is met late.
inline constexpr double kMaxTurnPerStep = 0.017453292519943295;
/// Extra distance beyond what the hand can close in one step at which contacts are already
/// considered (speculatively; they only act once they would close) [m].
inline constexpr double kContactSlop = 1e-5;

/// How far and how finely to push.
struct PushOptions {
  double distance = 0.5;        ///< total hand travel [m]
  double step = 1e-3;           ///< largest hand travel per integration step [m]
  double sampleSpacing = 1e-3;  ///< trajectory resolution in hand travel [m]; a smaller step is
                                ///< shortened to divide it, a larger one samples every step
  bool stopWhenGraspable =
      false;  ///< grippers only: end the push where the object becomes graspable
  /// Models that answer by lookup: where a lookup is in doubt about the pose only, answer with a
  /// bound (LazyPushResult::bounded) instead of running the engine. The engine ignores it.
  bool allowBounded = false;
  /// Models that answer by lookup: false says the caller reads no graspable travel of a push that
  /// does not stop there, so none is searched for (PushResult::graspableTravel stays empty where
  /// a lookup answers). The engine ignores it.
  bool findGraspableTravel = true;
  /// End the integration once nothing can change any more (docs/physics.md, "Steady states"):
  /// the object rides with the hand at a fixed pose in H, or rests where the hand can never
  /// touch it again. The remaining samples follow from that state; off only to check it.
  bool extrapolateSteadyStates = true;
};

/// One sample of a push trajectory.
struct PushSample {
  double travel;  ///< hand travel s from the start [m]
  Pose2 X_H0O;    ///< object pose in the hand's start frame H0
};

/// What a push did, for checking the simulation's health.
struct PushDiagnostics {
  int steps = 0;              ///< integration steps with the object in contact
  int freeSteps = 0;          ///< steps the hand travelled without touching the object
  int approximateSolves = 0;  ///< contact solves without an exact mode (see SolveStatus)
  int projections = 0;        ///< times overlap beyond kPenetrationTolerance was projected out
  int splitSteps =
      0;  ///< steps integrated in parts because the object turned faster than kMaxTurnPerStep
  double initialPenetration = 0.0;  ///< overlap of the start pose, projected out first [m]
  double maxPenetration =
      0.0;  ///< deepest overlap at the start of any later step or part of one, or at the end [m]
  double maxConeViolation = 0.0;  ///< max(|f_t| − μ f_n, −f_n) relative to the largest force
  double minHandPower = 0.0;  ///< min over steps of Σ f·vp / Σ|f| (≥ 0: the hand does work)
  int steadySteps = 0;  ///< steps not integrated: they follow from a steady state (PushOptions)
};

/// One simulated push: the object's trajectory, and when it became graspable.
struct PushResult {
  std::vector<PushSample> trajectory;  ///< at s = 0, every sample spacing, and the final travel
  bool moved = false;                  ///< the object's pose changed (by more than 1e-9 m or rad)
  std::optional<double> graspableTravel;  ///< first travel at which the object is graspable
  PushDiagnostics diagnostics;            ///< the simulation's step counts and error measures

  /// The object's pose in H0 at the last sample.
  const Pose2& finalPose() const { return trajectory.back().X_H0O; }
  /// Hand travel at the last sample [m] (short of the distance when stopped at graspable).
  double finalTravel() const { return trajectory.back().travel; }
};

/// The paper's graspability heuristic for a parallel gripper, in the hand frame: the COM is behind
/// the line joining the fingertips (x < fingertipX) and between the fingers' inner faces
/// (|y| < halfOpening).
struct GraspRegion {
  double fingertipX;   ///< x of the line joining the fingertips (the finger length) [m]
  double halfOpening;  ///< half the distance between the open fingers' inner faces [m]
  /// Whether a COM at com_H (hand frame) lies inside the region.
  bool contains(const Vec2& com_H) const {
    return com_H.x() < fingertipX && std::abs(com_H.y()) < halfOpening;
  }
};

/// Reusable simulator for one hand and one object (outlines are built once).
class CLUTTERPLAN_API PushSimulator {
 public:
  /// c is the limit-surface radius (≥ 0), mu the hand–object friction (≥ 0).
  PushSimulator(const Hand& hand, const Shape& object, double c, double mu);
  /// As above, with c the limit-surface radius of `object` under `pressure`.
  PushSimulator(const Hand& hand, const Shape& object, PressureDistribution pressure, double mu);
  /// Any rigid parts in the hand frame; `grasp` enables graspability detection.
  PushSimulator(const std::vector<HandPart>& parts, std::optional<GraspRegion> grasp,
                const Shape& object, double c, double mu);

  /// Pushes the object that starts at X_HO (pose in the hand's start frame). Throws
  /// InvalidArgument for a non-positive distance, step or sample spacing, or a non-finite pose.
  PushResult push(const Pose2& X_HO, const PushOptions& options = {});

  /// The object's limit-surface radius [m].
  double c() const { return c_; }
  /// The hand–object friction coefficient μ.
  double friction() const { return mu_; }
  /// The region in which the object is graspable; nullopt for a hand without one (a pusher).
  const std::optional<GraspRegion>& graspRegion() const { return grasp_; }

 private:
  HandContactFinder finder_;
  std::optional<GraspRegion> grasp_;
  double c_;
  double mu_;
  double objectRadius_;         // the object's farthest point from its COM [m]
  ShapeOutline objectOutline_;  // for its bounds at rest
  Aabb handBounds_;             // of every hand part, in H
};

/// One-shot wrapper: builds a PushSimulator for `hand` and `object` (c from `pressure`) and
/// pushes the object from X_HO.
CLUTTERPLAN_API PushResult simulatePush(const Hand& hand, const Shape& object,
                                        PressureDistribution pressure, double mu, const Pose2& X_HO,
                                        const PushOptions& options = {});
/// As above, with the limit-surface radius c given directly.
CLUTTERPLAN_API PushResult simulatePush(const Hand& hand, const Shape& object, double c, double mu,
                                        const Pose2& X_HO, const PushOptions& options = {});

/// The grasp region of a gripper (from its geometry), nullopt for a pusher.
CLUTTERPLAN_API std::optional<GraspRegion> graspRegionOf(const Hand& hand);

}  // namespace clutterplan
