// Step 1, the start pose: the hand on the target, backed up in 5 mm steps until no part overlaps
// an obstacle or an object sample, then bisected eight times between the last overlapping and
// the first free back-up. The search answers some steps without a test (a hand within the depth
// of the overlap just found still overlaps it, and each part tests only what its broad phase
// finds); this holds it to a plain search that tests every part against everything at every
// step, on generated table and shelf scenes with uncertainty samples.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>

#include "clutterplan/collision/collision.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/grasp_evaluator.hpp"
#include "clutterplan/scene/scene_generator.hpp"

namespace clutterplan {
namespace {

// True if some hand part at X_WH overlaps an obstacle or an object sample deeper than the contact
// tolerance.
bool handOverlaps(const PlanningContext& context, const Pose2& X_WH) {
  RoundedConvex part;
  for (const auto& p : context.handOutlines()) {
    p.outline.placeInto(X_WH * p.X_HS, part);
    for (int i = 0; i < context.obstacleCount(); ++i) {
      if (overlapsDeeperThan(part, context.obstacleRegion(static_cast<std::size_t>(i)),
                             kContactTolerance)) {
        return true;
      }
    }
    for (std::size_t o = 0; o < context.scene().objects.size(); ++o) {
      for (std::size_t k = 0; k < context.samplesOf(o).size(); ++k) {
        if (overlapsDeeperThan(part, context.objectRegion(o, k), kContactTolerance)) return true;
      }
    }
  }
  return false;
}

// The search as docs/primitives.md states it (no back-off), every step tested.
std::optional<Pose2> plainStartPose(const PlanningContext& context,
                                    const ActionCandidate& candidate, double maxBackup) {
  const double yaw = degToRad(candidate.approachDeg);
  const Pose2 onTarget(context.samplesOf(context.targetIndex()).front().translation() +
                           candidate.lateralOffset * Vec2(-std::sin(yaw), std::cos(yaw)),
                       yaw);
  auto at = [&](double s) { return onTarget.translated(s * onTarget.xAxis()); };
  double backup = 0.0;
  while (handOverlaps(context, at(-backup))) {
    backup += kBackupStep;
    if (backup > maxBackup) return std::nullopt;
  }
  if (backup > 0.0) {
    double lo = backup - kBackupStep;
    double hi = backup;
    for (int i = 0; i < 8; ++i) {
      const double mid = 0.5 * (lo + hi);
      (handOverlaps(context, at(-mid)) ? lo : hi) = mid;
    }
    backup = hi;
  }
  return at(-backup);
}

TEST(StartPose, IsThePoseAPlainSearchFinds) {
  int found = 0;
  int none = 0;
  int backedUp = 0;
  for (const bool shelf : {false, true}) {
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      SceneGeneratorOptions options;
      options.seed = seed;
      options.shelf = shelf;
      options.uncertainty = PoseUncertainty{0.005, 0.005, degToRad(3.0)};
      options.uncertaintySamples = 4;
      const Scene scene = generateScene(options);
      const PlanningContext context(scene, std::make_shared<DirectPushModel>());
      ActionCandidate candidate;
      for (int a = 0; a < 36; ++a) {
        for (int l = -4; l <= 4; ++l) {
          candidate.approachDeg = 10.0 * a;
          candidate.lateralOffset = 0.01 * l;
          const auto expected = plainStartPose(context, candidate, 0.5);
          const auto start = graspStartPose(context, candidate, 0.5);
          ASSERT_EQ(start.has_value(), expected.has_value())
              << "seed " << seed << (shelf ? " shelf" : " table") << ", approach "
              << candidate.approachDeg << "°, offset " << candidate.lateralOffset;
          if (!start) {
            ++none;
            continue;
          }
          ++found;
          const double backup = (start->translation() - expected->translation()).norm();
          // The same steps give the same pose; a step answered wrongly moves it 20 µm or more.
          EXPECT_LT(backup, 1e-9) << "seed " << seed << (shelf ? " shelf" : " table")
                                  << ", approach " << candidate.approachDeg << "°, offset "
                                  << candidate.lateralOffset;
          EXPECT_EQ(start->yaw(), expected->yaw());
          const Vec2 onTarget = context.samplesOf(context.targetIndex()).front().translation();
          if ((start->translation() - onTarget).norm() > 0.05) ++backedUp;
        }
      }
    }
  }
  EXPECT_GT(found, 2000);
  EXPECT_GT(backedUp, 1000);
  EXPECT_GT(none, 0);
}

}  // namespace
}  // namespace clutterplan
