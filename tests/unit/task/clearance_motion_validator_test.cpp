// The transit's motion check (src/task/clearance_motion_validator.cpp) skips states that an
// earlier state's clearance proves clear; its answers must be OMPL's discrete check's, or the
// transits (and so the plans) would change.
#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <memory>
#include <random>

#include "clutterplan/planning/grasp_primitive.hpp"
#include "clutterplan/scene/scene_generator.hpp"
#include "clutterplan/task/transit.hpp"
#include "task/clearance_motion_validator.hpp"

namespace clutterplan {
namespace {

namespace ob = ompl::base;

TEST(ClearanceMotionValidator, AnswersAsTheDiscreteCheckDoes) {
  DenseShelfOptions shelf;
  shelf.cylinders = 20;
  shelf.seed = 3;
  const Scene scene = generateDenseShelf(shelf);
  const PlanningContext context(scene, std::make_shared<DirectPushModel>());
  const double clearance = 0.005;
  const WorldRect bounds = transitBounds(context, {});

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds box(2);
  box.setLow(0, bounds.min.x());
  box.setLow(1, bounds.min.y());
  box.setHigh(0, bounds.max.x());
  box.setHigh(1, bounds.max.y());
  space->setBounds(box);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  auto poseOf = [](const ob::State* state) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return Pose2(s->getX(), s->getY(), s->getYaw());
  };
  si->setStateValidityChecker([&](const ob::State* state) {
    return handIsClear(context, poseOf(state), clearance, bounds);
  });
  si->setStateValidityCheckingResolution(0.004 / space->getMaximumExtent());  // as transits do
  si->setup();
  const detail::ClearanceMotionValidator skipping(si, context, clearance, bounds,
                                                  detail::handReach(context));
  const ob::DiscreteMotionValidator discrete(si);

  // Motions from valid poses inside and outside the shelf: to poses anywhere, and short ones.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  auto draw = [&](ob::ScopedState<ob::SE2StateSpace>& s) {
    s->setXY(bounds.min.x() + unit(rng) * (bounds.max.x() - bounds.min.x()),
             bounds.min.y() + unit(rng) * (bounds.max.y() - bounds.min.y()));
    s->setYaw((2.0 * unit(rng) - 1.0) * M_PI);
  };
  int valid = 0;
  int invalid = 0;
  for (int i = 0; i < 2000; ++i) {
    do draw(from);
    while (!si->isValid(from.get()));
    if (i % 4 == 0) {
      draw(to);
    } else {
      // Short moves, RRTConnect's range, and turns almost on the spot (where the fingers swing
      // farthest for the least translation).
      const double reach = i % 4 == 1 ? 0.05 : i % 4 == 2 ? 0.2 : 0.01;
      const double turn = i % 4 == 3 ? M_PI : 0.5;
      to->setXY(from->getX() + reach * (2.0 * unit(rng) - 1.0),
                from->getY() + reach * (2.0 * unit(rng) - 1.0));
      to->setYaw(from->getYaw() + turn * (2.0 * unit(rng) - 1.0));
      space->enforceBounds(to.get());
    }
    const bool expected = discrete.checkMotion(from.get(), to.get());
    ASSERT_EQ(skipping.checkMotion(from.get(), to.get()), expected) << "motion " << i;
    ++(expected ? valid : invalid);
  }
  EXPECT_GT(valid, 200);  // both answers are well represented
  EXPECT_GT(invalid, 200);
}

}  // namespace
}  // namespace clutterplan
