// The fidelity checks of grasp evaluation that do not depend on the push database: a target too
// wide for the opening, an obstacle between the fingers where they close, and two pushed objects
// that only meet when their (independent) pressure distributions differ.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "clutterplan/planning/grasp_evaluator.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;

constexpr GraspPolicy kClutter{true, true, 0.5, 5e-3};
constexpr GraspPolicy kStatic{false, false, 0.5, 5e-3};

ActionOutcome evaluate(
    const Scene& scene, const GraspPolicy& policy,
    std::shared_ptr<const ObjectPushModel> model = std::make_shared<DirectPushModel>()) {
  PlanningContext context(scene, std::move(model));
  return evaluateGrasp(context, {0, 0.0, 0.0}, policy);
}

// A target on an open table; the hand approaches along world +x.
Scene table(const Shape& target) {
  Scene scene;
  scene.name = "table";
  scene.physics.pressure = {PressureDistribution::kCenter, PressureDistribution::kPeriphery};
  scene.objects.push_back({"target", target, Pose2(0.3, 0.3, 0.0), true, {}, {}});
  return scene;
}

TEST(ClosingChecks, ATargetWiderThanTheOpeningLessTheMarginIsRefused) {
  // 8.8 cm across the 9 cm opening: it slides between the fingers, but not with the 5 mm the
  // closing needs.
  const auto wide = evaluate(table(Box(Vec2(0.06, 0.088))), kClutter);
  EXPECT_EQ(wide.reasonCode, reason::kTargetTooWide) << wide.reason;
  EXPECT_THAT(wide.reason, HasSubstr("0.088 m across the fingers"));
  const auto fits = evaluate(table(Box(Vec2(0.06, 0.08))), kClutter);
  EXPECT_TRUE(fits.feasible) << fits.reason;
  // static_grasp too: the target is judged where it stands (0.086 m: the fingers pass it).
  const auto standing = evaluate(table(Box(Vec2(0.04, 0.086))), kStatic);
  EXPECT_EQ(standing.reasonCode, reason::kTargetTooWide) << standing.reason;
}

TEST(ClosingChecks, AnObstacleBetweenTheFingersBlocksTheGrasp) {
  Scene scene = table(Box(Vec2(0.04, 0.04)));
  // A thin post beside the target, inside the opening and clear of every part's sweep: only
  // the closing fingers would meet it.
  scene.obstacles.push_back({"post", Circle(0.008), Pose2(0.31, 0.335, 0.0)});
  const auto e = evaluate(scene, kClutter);
  EXPECT_EQ(e.reasonCode, reason::kHandBlocked) << e.reason;
  EXPECT_THAT(e.reason, HasSubstr("'post' stands between the fingers where they close"));
  scene.obstacles.back().X_WO = Pose2(0.31, 0.36, 0.0);  // beside the finger, outside
  EXPECT_TRUE(evaluate(scene, kClutter).feasible);
}

// A scripted model: the target rides on the palm once it reaches it (1 cm in) and is graspable
// after 4 cm, centred between the fingers; each listed (object,
// pressure) moves in a straight line to a point given in the hand's start frame, arriving at
// the end of the push; everything else stays put.
class ScriptedModel final : public ObjectPushModel {
 public:
  std::map<std::pair<std::size_t, PressureDistribution>, Vec2> destinations;

  std::string name() const override { return "scripted"; }
  PushResult predict(const Scene& scene, std::size_t object, PressureDistribution pressure,
                     const Pose2& X_H0O, const PushOptions& options) const override {
    PushResult r;
    const bool target = scene.objects[object].target;
    const double distance = target ? std::min(options.distance, 0.04) : options.distance;
    const auto it = destinations.find({object, pressure});
    for (int i = 0; i <= 40; ++i) {
      const double s = distance * i / 40.0;
      Pose2 X = X_H0O;
      if (target) X = Pose2(X_H0O.x() + std::max(0.0, s - 0.01), X_H0O.y(), X_H0O.yaw());
      if (it != destinations.end()) {
        const double w = distance > 0 ? s / distance : 1.0;
        X = Pose2((1 - w) * X_H0O.translation() + w * it->second, X_H0O.yaw());
      }
      r.trajectory.push_back({s, X});
    }
    r.moved = target || it != destinations.end();
    if (target) r.graspableTravel = 0.04;
    return r;
  }
};

TEST(PressureCombinations, TwoPushedObjectsThatMeetOnlyUnderMixedPressuresAreRejected) {
  Scene scene = table(Circle(0.01));
  // The hand starts with its palm 1 cm behind the target, at world (0.29, 0.3): a and b stand
  // in front of the left and right fingertips.
  scene.objects.push_back({"a", Circle(0.01), Pose2(0.29 + 0.07, 0.3 + 0.06, 0.0), false, {}, {}});
  scene.objects.push_back({"b", Circle(0.01), Pose2(0.29 + 0.07, 0.3 - 0.06, 0.0), false, {}, {}});
  auto model = std::make_shared<ScriptedModel>();
  const Vec2 meet(0.2, 0.0);  // in the hand's start frame
  model->destinations[{1, PressureDistribution::kCenter}] = meet;
  model->destinations[{2, PressureDistribution::kPeriphery}] = meet;
  // Under one pressure distribution for both, one of them stays behind: no collision. Under
  // centre for a and periphery for b both arrive at the same point.
  const auto e = evaluate(scene, kClutter, model);
  ASSERT_FALSE(e.feasible);
  EXPECT_EQ(e.reasonCode, reason::kPushedObjectCollides);
  EXPECT_THAT(e.reason, HasSubstr("'a' hits 'b'"));
  EXPECT_THAT(e.reason, HasSubstr("center for 'a', periphery for 'b'"));
  // With a single distribution they never meet.
  scene.physics.pressure = {PressureDistribution::kCenter};
  const auto single = evaluate(scene, kClutter, model);
  EXPECT_TRUE(single.feasible) << single.reason;
}

}  // namespace
}  // namespace clutterplan
