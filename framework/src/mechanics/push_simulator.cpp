#include "clutterplan/mechanics/push_simulator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/contact_solver.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"

namespace clutterplan {
namespace {

// Contacts are looked for within this many steps of travel: the hand closes one step's worth, and
// a turning object can sweep toward a part faster than the hand moves.
constexpr double kSpeculativeSteps = 2.0;
constexpr int kMaxProjectionPasses = 4;
constexpr double kMovedThreshold = 1e-9;
// A step is split into at most this many parts, however fast the object turns (at c = 0 a
// contact off the centre of mass spins it without bound).
constexpr int kMaxStepParts = 64;
// A step that changes the object's pose in the hand frame by no more than this [m, rad] leaves
// it in a steady state: the next step starts where this one did, so it does the same.
constexpr double kSteadyTolerance = 1e-12;

// The hand frame at travel s, seen from the start frame, is a translation by s along x.
Pose2 objectInHand(const Pose2& X_H0O, double s) { return X_H0O.translated(Vec2(-s, 0.0)); }

// Nearest first: the solver keeps the first kMaxSolverContacts.
void sortByGap(HandContactSet& set) {
  std::sort(set.contacts.begin(), set.contacts.begin() + set.count,
            [](const HandContact& a, const HandContact& b) { return a.gap < b.gap; });
}

void validateInputs(double c, double mu) {
  if (!(std::isfinite(c) && c >= 0.0)) {
    throw InvalidArgument(fmt::format("push: limit-surface radius c must be >= 0, got {}", c));
  }
  if (!(std::isfinite(mu) && mu >= 0.0)) {
    throw InvalidArgument(fmt::format("push: friction must be >= 0, got {}", mu));
  }
}

}  // namespace

std::optional<GraspRegion> graspRegionOf(const Hand& hand) {
  const GripperGeometry* g = hand.gripper();
  if (g == nullptr) return std::nullopt;
  return GraspRegion{g->fingerLength, 0.5 * g->opening};
}

PushSimulator::PushSimulator(const std::vector<HandPart>& parts, std::optional<GraspRegion> grasp,
                             const Shape& object, double c, double mu)
    : finder_(parts, object),
      grasp_(grasp),
      c_(c),
      mu_(mu),
      objectRadius_(object.boundingRadius()),
      objectOutline_(object) {
  validateInputs(c, mu);
  for (const HandPart& part : parts) {
    handBounds_.extend(RoundedConvex::fromShape(part.placed.shape, part.placed.X_PS).bounds());
  }
}

PushSimulator::PushSimulator(const Hand& hand, const Shape& object, double c, double mu)
    : PushSimulator(hand.parts(), graspRegionOf(hand), object, c, mu) {}

PushSimulator::PushSimulator(const Hand& hand, const Shape& object, PressureDistribution pressure,
                             double mu)
    : PushSimulator(hand, object, limitSurfaceRadius(object, pressure), mu) {}

PushResult PushSimulator::push(const Pose2& X_HO, const PushOptions& options) {
  if (!(std::isfinite(options.distance) && options.distance > 0.0 && std::isfinite(options.step) &&
        options.step > 0.0 && std::isfinite(options.sampleSpacing) &&
        options.sampleSpacing > 0.0)) {
    throw InvalidArgument(
        fmt::format("push: distance, step and sample spacing must be positive, got {}, {}, {}",
                    options.distance, options.step, options.sampleSpacing));
  }
  if (!X_HO.isFinite()) throw InvalidArgument("push: the object pose is not finite");

  // Steps land exactly on the sample points: h divides the sample spacing.
  const int stepsPerSample =
      std::max(1, static_cast<int>(std::ceil(options.sampleSpacing / options.step - 1e-9)));
  const double h =
      options.step >= options.sampleSpacing ? options.step : options.sampleSpacing / stepsPerSample;
  const int sampleEvery = options.step >= options.sampleSpacing ? 1 : stepsPerSample;
  const double distance = options.distance;
  const long fullSteps = static_cast<long>(std::floor(distance / h + 1e-9));
  const bool partialStep = distance - fullSteps * h > 1e-12;
  const long totalSteps = fullSteps + (partialStep ? 1 : 0);
  // The last step is the partial one when the distance is not a whole number of steps.
  auto travelAt = [&](long i) { return i >= totalSteps ? distance : std::min(distance, i * h); };

  PushResult result;
  result.trajectory.reserve(static_cast<std::size_t>(totalSteps / sampleEvery + 3));
  PushDiagnostics& diag = result.diagnostics;
  diag.minHandPower = std::numeric_limits<double>::infinity();

  Pose2 pose = X_HO;
  result.trajectory.push_back({0.0, pose});
  auto graspable = [&](const Pose2& X_H0O, double s) {
    return grasp_ && grasp_->contains(objectInHand(X_H0O, s).translation());
  };
  if (graspable(pose, 0.0)) {
    result.graspableTravel = 0.0;
    if (options.stopWhenGraspable) return result;
  }

  std::array<ContactInput, kMaxSolverContacts> inputs;
  // The contacts within maxGap of the object at q and travel t. Overlap deeper than the
  // tolerance (left by the previous step) is measured into `worst` and removed.
  auto settle = [&](Pose2& q, double t, double maxGap, double& worst) {
    HandContactSet set = finder_.find(objectInHand(q, t), maxGap);
    for (int pass = 0; pass < kMaxProjectionPasses; ++pass) {
      int deepest = -1;
      double deepestGap = 0.0;
      for (int k = 0; k < set.count; ++k) {
        if (set.contacts[k].gap < deepestGap) {
          deepestGap = set.contacts[k].gap;
          deepest = k;
        }
      }
      if (pass == 0) worst = std::max(worst, -deepestGap);
      if (deepest < 0 || deepestGap >= -kPenetrationTolerance) break;
      const Vec2 shift = -deepestGap * set.contacts[deepest].normal_H;
      q = q.translated(shift);
      ++diag.projections;
      set = finder_.find(objectInHand(q, t), maxGap);
    }
    return set;
  };
  // The object's body twist under the contacts of `set` (sorted by gap) over a step of dt. The
  // pusher moves at unit speed along the hand's +x; the gap enters as a velocity offset so a
  // contact acts only once it would close within the step.
  auto solve = [&](const HandContactSet& set, const Pose2& q, double t, double dt) {
    const int count = std::min(set.count, kMaxSolverContacts);
    const Pose2 X_OH = objectInHand(q, t).inverse();
    const Vec2 vp_O = X_OH.rotate(Vec2(1.0, 0.0));
    for (int k = 0; k < count; ++k) {
      const HandContact& hc = set.contacts[k];
      const Vec2 n_O = X_OH.rotate(hc.normal_H);
      inputs[k] = {X_OH * hc.point_H, n_O, vp_O - (hc.gap / dt) * n_O, mu_};
    }
    const ContactSolution sol = solveContacts(c_, std::span(inputs.data(), count));
    if (sol.status != SolveStatus::kSolved) ++diag.approximateSolves;
    double forceSum = 0.0;
    double power = 0.0;
    double largest = 0.0;
    for (int k = 0; k < count; ++k) {
      const Vec2 f = sol.force(k, inputs[k].normal);
      forceSum += f.norm();
      power += f.dot(vp_O);
      largest = std::max(largest, f.norm());
    }
    if (largest > 0.0) {
      for (int k = 0; k < count; ++k) {
        const double fn = sol.normalForce[k];
        const double ft = sol.tangentialForce[k];
        diag.maxConeViolation =
            std::max({diag.maxConeViolation, (std::abs(ft) - mu_ * fn) / largest, -fn / largest});
      }
      diag.minHandPower = std::min(diag.minHandPower, power / forceSum);
    }
    return sol.twist;
  };
  // The pose after dt more travel from q at travel t, where V is the twist solved for the whole
  // step. A step in which the object would turn more than kMaxTurnPerStep goes in parts that each
  // turn about that much, every part with its own contacts (looked for far enough out for a corner
  // swinging in) and its own solve: a fast-spinning corner follows its arc instead of the chord.
  auto advance = [&](const Pose2& q, double t, double dt, const Twist& V) {
    if (std::abs(V.z()) * dt <= kMaxTurnPerStep) return integrateBodyTwist(q, V, dt);
    const double shortest = dt / kMaxStepParts;
    // The part that turns about kMaxTurnPerStep under W, never shorter than `shortest`, and the
    // whole remainder when less than `shortest` would be left after it.
    auto partFor = [&](const Twist& W, double left) {
      if (std::abs(W.z()) * left <= kMaxTurnPerStep) return left;
      const double part = std::max(shortest, kMaxTurnPerStep / std::abs(W.z()));
      return left - part < shortest ? left : part;
    };
    Pose2 p = q;
    Twist W = V;
    double done = 0.0;
    double unused = 0.0;  // the step's start was measured by the caller
    for (int part = 0; part < kMaxStepParts && done < dt; ++part) {
      const double left = dt - done;
      double hp = part + 1 == kMaxStepParts ? left : partFor(W, left);
      // Far enough out for a corner swinging in as fast as the last part turned.
      const double turn = std::min(kPi, std::max(kMaxTurnPerStep, std::abs(W.z()) * hp));
      const double reach = kSpeculativeSteps * hp + kContactSlop + turn * objectRadius_;
      HandContactSet sub = settle(p, t + done, reach, part == 0 ? unused : diag.maxPenetration);
      sortByGap(sub);
      W = sub.count == 0 ? Twist::Zero() : solve(sub, p, t + done, hp);
      if (part + 1 < kMaxStepParts && partFor(W, hp) < 0.5 * hp) {
        hp = partFor(W, hp);  // it turns faster here than the last part did
        W = solve(sub, p, t + done, hp);
      }
      p = integrateBodyTwist(p, W, hp);
      done = hp == left ? dt : done + hp;
    }
    return p;
  };

  // Whether the object, untouched and at rest at X_H (hand frame), is out of the hand's reach
  // for good: the hand only moves along +x, so beside its y band or behind it, it never arrives.
  auto outOfReach = [&](const Pose2& X_H) {
    const Aabb object = objectOutline_.placed(X_H).bounds();
    const double margin = 2.0 * kContactSlop;
    return object.min.y() - margin > handBounds_.max.y() ||
           object.max.y() + margin < handBounds_.min.y() ||
           object.max.x() + margin < handBounds_.min.x();
  };
  auto samePose = [](const Pose2& a, const Pose2& b) {
    return std::abs(a.x() - b.x()) <= kSteadyTolerance &&
           std::abs(a.y() - b.y()) <= kSteadyTolerance &&
           std::abs(wrapAngle(a.yaw() - b.yaw())) <= kSteadyTolerance;
  };

  long i = 0;
  while (i < totalSteps) {
    const double s = travelAt(i);
    const double hStep = travelAt(i + 1) - s;
    const double maxGap = kSpeculativeSteps * hStep + kContactSlop;
    const Pose2 startPose = pose;  // before this step's projection, as the next step's will be
    // Overlap left by the previous step is measured (and if deep, removed) here.
    double& worst = i == 0 ? diag.initialPenetration : diag.maxPenetration;
    HandContactSet set = settle(pose, s, maxGap, worst);

    long stepsTaken = 1;
    Twist V = Twist::Zero();
    if (set.count == 0) {
      // Nothing within reach: the object stays put; skip every step the separation allows.
      const double reach = set.minSeparation - kContactSlop;
      if (reach > 2.0 * h) stepsTaken = std::max<long>(1, static_cast<long>(reach / h) - 1);
      stepsTaken = std::min(stepsTaken, totalSteps - i);
      diag.freeSteps += static_cast<int>(stepsTaken);
    } else {
      sortByGap(set);
      V = solve(set, pose, s, hStep);
      ++diag.steps;
      if (std::abs(V.z()) * hStep > kMaxTurnPerStep) ++diag.splitSteps;
    }

    const long next = i + stepsTaken;
    const double sNext = travelAt(next);
    Pose2 nextPose = set.count == 0 ? pose : advance(pose, s, hStep, V);

    if (grasp_ && !result.graspableTravel && graspable(nextPose, sNext)) {
      // Interpolate where the COM crossed the fingertip line, as if the pose were linear within
      // the step (it nearly is, but for a step integrated in parts).
      const double before = objectInHand(pose, s).x() - grasp_->fingertipX;
      const double after = objectInHand(nextPose, sNext).x() - grasp_->fingertipX;
      double sCross = sNext;
      if (before >= 0.0 && after < 0.0) sCross = s + (sNext - s) * before / (before - after);
      result.graspableTravel = sCross;
      if (options.stopWhenGraspable) {
        const Pose2 stopPose = set.count == 0 ? pose : advance(pose, s, sCross - s, V);
        // Samples passed during free travel before the crossing.
        for (long j = i + 1; j < next; ++j) {
          if (j % sampleEvery == 0 && travelAt(j) < sCross)
            result.trajectory.push_back({travelAt(j), pose});
        }
        result.trajectory.push_back({sCross, stopPose});
        pose = stopPose;
        break;
      }
    }

    for (long j = i + 1; j <= next; ++j) {
      if (j % sampleEvery == 0 || j == totalSteps) {
        result.trajectory.push_back({travelAt(j), j == next ? nextPose : pose});
      }
    }
    pose = nextPose;
    i = next;

    // A steady state: carried at a fixed pose in H (a full step in contact that ended where it
    // began, seen from the hand), or at rest out of reach. Every later step would repeat this
    // one, so the remaining samples follow without integrating.
    if (!options.extrapolateSteadyStates || i >= totalSteps) continue;
    const bool carried = set.count > 0 && stepsTaken == 1 &&
                         samePose(objectInHand(nextPose, sNext), objectInHand(startPose, s));
    const bool resting = set.count == 0 && outOfReach(objectInHand(pose, sNext));
    if (!carried && !resting) continue;
    diag.steadySteps += static_cast<int>(totalSteps - i);
    for (long j = i + 1; j <= totalSteps; ++j) {
      if (j % sampleEvery != 0 && j != totalSteps) continue;
      const double advanced = carried ? travelAt(j) - sNext : 0.0;
      result.trajectory.push_back({travelAt(j), pose.translated(Vec2(advanced, 0.0))});
    }
    pose = result.trajectory.back().X_H0O;
    break;
  }

  // Overlap left after the final step.
  const double sEnd = result.trajectory.back().travel;
  const HandContactSet last = finder_.find(objectInHand(pose, sEnd), 0.0);
  for (int k = 0; k < last.count; ++k) {
    diag.maxPenetration = std::max(diag.maxPenetration, -last.contacts[k].gap);
  }
  if (!std::isfinite(diag.minHandPower)) diag.minHandPower = 0.0;
  const Pose2& end = result.finalPose();
  result.moved = (end.translation() - X_HO.translation()).norm() > kMovedThreshold ||
                 std::abs(wrapAngle(end.yaw() - X_HO.yaw())) > kMovedThreshold;
  return result;
}

PushResult simulatePush(const Hand& hand, const Shape& object, PressureDistribution pressure,
                        double mu, const Pose2& X_HO, const PushOptions& options) {
  return PushSimulator(hand, object, pressure, mu).push(X_HO, options);
}

PushResult simulatePush(const Hand& hand, const Shape& object, double c, double mu,
                        const Pose2& X_HO, const PushOptions& options) {
  return PushSimulator(hand, object, c, mu).push(X_HO, options);
}

}  // namespace clutterplan
