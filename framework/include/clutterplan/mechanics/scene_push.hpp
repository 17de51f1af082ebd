#pragma once
// A linear push of the hand through a whole scene, predicted the paper's way: every object moves
// in isolation (contact with the hand only), and wherever a predicted footprint meets another
// object or an obstacle, or the hand sweeps through an obstacle, that is reported as a collision,
// since the isolated predictions no longer hold there (Section II-C, steps 3 and 4).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/scene/scene.hpp"

namespace clutterplan {

/// Most poses a bounded prediction names at one travel (LazyPushResult::bounded).
inline constexpr int kMaxBoundPoses = 6;
/// Room for the poses of a bounded prediction; boundsAt() returns how many it filled.
using BoundPoses = std::array<Pose2, kMaxBoundPoses>;

/// A pose as the numbers a Pose2 holds (translation [m], yaw [rad]) without the cosine and sine
/// it computes: for a pose that is only moved to another frame, as a prediction in H0 is moved
/// to the world. compose() gives the numbers of Pose2's X_AB * X_BC.
struct PlanarPose {
  Vec2 p{0.0, 0.0};  ///< translation [m]
  double yaw = 0.0;  ///< rotation [rad], as a Pose2 would hold it

  /// The numbers of X.
  static PlanarPose of(const Pose2& X) { return {X.translation(), X.yaw()}; }
  /// The Pose2 of these numbers (its trigonometry computed here).
  Pose2 pose() const { return Pose2(p, yaw); }
  /// X_AB * this, with the numbers of Pose2::operator*.
  PlanarPose composedAfter(const Pose2& X_AB) const {
    return {X_AB * p, wrapAngle(X_AB.yaw() + yaw)};
  }
};
/// boundsAt()'s poses as PlanarPose.
using PlanarBoundPoses = std::array<PlanarPose, kMaxBoundPoses>;

/// Object poses of one push looked up on demand (the push database's prepared queries).
class CLUTTERPLAN_API PushPoseSource {
 public:
  virtual ~PushPoseSource();
  /// The object's pose in the hand's start frame after `travel` of hand travel.
  virtual Pose2 poseAt(double travel) const = 0;
  /// Poses whose footprints, hulled, bound where the object is after `travel` when poseAt()
  /// alone is not trusted (the rows a lookup blends, each on its own); returns how many were
  /// written. The default: poseAt() alone.
  virtual int boundsAt(double travel, BoundPoses& out) const;
  /// poseAt()'s numbers without its trigonometry. The default converts poseAt().
  virtual PlanarPose planarPoseAt(double travel) const;
  /// boundsAt()'s numbers without their trigonometry, less its first pose (poseAt()) unless
  /// `withPose`; returns how many were written. The default converts boundsAt().
  virtual int planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const;
  /// A box in H0 holding planarPoseAt(t)'s position for every t in [from, to], found without
  /// computing those poses (for a broad phase); false if the source knows none. The default:
  /// false.
  virtual bool positionBounds(double from, double to, Aabb& out) const;
};

/// A prediction whose trajectory samples are computed only when asked for, with the same numbers
/// as ObjectPushModel::predict's trajectory: for callers that check a few samples of a long
/// trajectory. Either a whole PushResult or a PushPoseSource sampled every `spacing`.
class CLUTTERPLAN_API LazyPushResult {
 public:
  LazyPushResult() = default;
  /// Wraps a complete prediction (from any model).
  explicit LazyPushResult(PushResult result);
  /// Samples `source` at 0, spacing, 2·spacing, … and at `distance`.
  LazyPushResult(std::shared_ptr<const PushPoseSource> source, double distance, double spacing);

  bool moved = false;                     ///< the object's pose changed (as PushResult::moved)
  std::optional<double> graspableTravel;  ///< first travel at which the object is graspable
  /// Set when a model that answers by lookup asked the engine instead: why (for counting and
  /// for reports); nullptr when answered as the model normally does.
  const char* fallbackReason = nullptr;
  /// A bounded answer (only where PushOptions::allowBounded asked for one): the poses are a
  /// blend the model does not trust alone, and the object is taken to be somewhere within the
  /// hull of boundsAt()'s footprints (grown by kBoundMargin and the turn between them). The
  /// graspable travel is still the model's answer. boundReason says why it was not trusted.
  bool bounded = false;
  const char* boundReason = nullptr;  ///< the doubt's name (PushLookupDoubt) when bounded

  /// Number of trajectory samples.
  std::size_t size() const { return count_; }
  /// Hand travel of sample i, as in PushResult::trajectory[i].travel.
  double travel(std::size_t i) const {
    if (!eager_.empty()) return eager_[i].travel;
    return hasEnd_ && i + 1 == count_ ? distance_ : static_cast<double>(i) * spacing_;
  }
  /// Object pose of sample i in H0, as in PushResult::trajectory[i].X_H0O.
  Pose2 pose(std::size_t i) const {
    return eager_.empty() ? source_->poseAt(travel(i)) : eager_[i].X_H0O;
  }
  /// Hand travel of the last sample [m].
  double finalTravel() const { return travel(count_ - 1); }
  /// PushPoseSource::boundsAt of a looked-up result at `travel`; poseAtTravel alone otherwise.
  int boundsAt(double travel, BoundPoses& out) const;
  /// pose(i)'s numbers, without computing its trigonometry where it is looked up.
  PlanarPose planarPose(std::size_t i) const {
    return eager_.empty() ? source_->planarPoseAt(travel(i)) : PlanarPose::of(eager_[i].X_H0O);
  }
  /// boundsAt()'s numbers (PushPoseSource::planarBoundsAt), less the first unless `withPose`.
  int planarBoundsAt(double travel, PlanarBoundPoses& out, bool withPose) const;
  /// A box in H0 holding the positions of samples first to last (first ≤ last < size()), from
  /// the source's PushPoseSource::positionBounds where it is looked up (false if it knows none),
  /// from the samples themselves otherwise.
  bool positionBounds(std::size_t first, std::size_t last, Aabb& out) const;

 private:
  std::vector<PushSample> eager_;  ///< the whole trajectory, when not looked up lazily
  std::shared_ptr<const PushPoseSource> source_;
  double distance_ = 0.0;
  double spacing_ = 0.0;
  std::size_t count_ = 0;
  bool hasEnd_ = false;  ///< a last sample at `distance_`, off the spacing
};

/// Predicts one object's motion under a push of the hand along its +x. Implementations: the
/// quasi-static engine (DirectPushModel) and the pre-computed database (pushdb layer).
class CLUTTERPLAN_API ObjectPushModel {
 public:
  virtual ~ObjectPushModel();
  /// Short name for output, e.g. "quasistatic".
  virtual std::string name() const = 0;
  /// Trajectory of scene.objects[objectIndex] starting at X_H0O (its pose in the hand's start
  /// frame), for a push of `options.distance`. Safe to call concurrently.
  virtual PushResult predict(const Scene& scene, std::size_t objectIndex,
                             PressureDistribution pressure, const Pose2& X_H0O,
                             const PushOptions& options) const = 0;
  /// predict(), with the trajectory computed sample by sample when asked for where the model
  /// can (the default wraps predict()). A model that answers by lookup decides here when to
  /// ask the engine instead, and says so in fallbackReason.
  virtual LazyPushResult predictLazy(const Scene& scene, std::size_t objectIndex,
                                     PressureDistribution pressure, const Pose2& X_H0O,
                                     const PushOptions& options) const;
};

/// Runs the quasi-static engine for every prediction.
class CLUTTERPLAN_API DirectPushModel final : public ObjectPushModel {
 public:
  std::string name() const override { return "quasistatic"; }
  PushResult predict(const Scene& scene, std::size_t objectIndex, PressureDistribution pressure,
                     const Pose2& X_H0O, const PushOptions& options) const override;
};

/// One object's predicted motion under one pressure distribution.
struct ObjectPushPrediction {
  std::size_t objectIndex = 0;                                     ///< index into scene.objects
  PressureDistribution pressure = PressureDistribution::kUniform;  ///< assumed for this object
  PushResult result;                                               ///< in the hand's start frame H0
  std::vector<PushSample> trajectory_W;  ///< the same samples, poses in the world (X_WO)
};

/// Where a prediction stops being trustworthy.
struct PredictedCollision {
  std::string a;  ///< the moving object, or "hand"
  std::string b;  ///< the object or obstacle it meets
  /// The pressure distribution of the predictions that collide.
  PressureDistribution pressure = PressureDistribution::kUniform;
  double travel = 0.0;  ///< hand travel at the first overlap [m]
};

/// Every object's predicted motion under one push, and where those predictions collide.
struct ScenePushPrediction {
  double distance = 0.0;  ///< hand travel simulated [m] (shorter when stopped at graspable)
  std::vector<ObjectPushPrediction> objects;  ///< object-major, then pressure, scene order
  /// Hand travel at which the target is graspable under every pressure distribution; nullopt if
  /// it is not under one of them, or the hand is not a gripper.
  std::optional<double> targetGraspableAt;
  /// Ordered by pressure; within one, the hand's collisions with obstacles first (in obstacle
  /// order), then the objects' by travel.
  std::vector<PredictedCollision> collisions;
};

/// A linear push of the hand through a scene, for predictScenePush().
struct ScenePushRequest {
  Pose2 X_WH0;                     ///< hand start pose in the world
  double distance = 0.0;           ///< hand travel [m]
  bool stopWhenGraspable = false;  ///< end every pressure's push where the target becomes graspable
  double step = 1e-3;              ///< integration step and trajectory resolution [m]
};

/// Predicts with `model` each object's motion, in isolation, under each of the scene's pressure
/// distributions, and reports the collisions where those predictions no longer hold.
CLUTTERPLAN_API ScenePushPrediction predictScenePush(const Scene& scene,
                                                     const ScenePushRequest& request,
                                                     const ObjectPushModel& model);

/// Object pose at hand travel s, interpolated between trajectory samples (yaw along the short
/// way); before the first sample the first pose, after the last the last pose.
CLUTTERPLAN_API Pose2 poseAtTravel(const std::vector<PushSample>& trajectory, double s);

}  // namespace clutterplan
