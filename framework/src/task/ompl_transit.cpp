// The OMPL adapter for transits: SE(2) for the hand's pose, a validity checker over the planning
// context's state, RRTConnect seeded locally, and a deterministic greedy shortcut instead of
// OMPL's randomised simplifier (whose generator cannot be seeded per call in OMPL 1.5).
#include <fmt/format.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "clearance_motion_validator.hpp"
#include "clutterplan/planning/hand_clearance.hpp"
#include "clutterplan/task/transit.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace clutterplan {
namespace {

constexpr double kResolution = 0.004;  // motions are checked every 4 mm

// OMPL's console goes to the project's logger (its informational lines at debug level).
class SpdlogOutput final : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& text, ompl::msg::LogLevel level, const char*, int) override {
    switch (level) {
      case ompl::msg::LOG_ERROR:
        spdlog::error("OMPL: {}", text);
        break;
      case ompl::msg::LOG_WARN:
        spdlog::warn("OMPL: {}", text);
        break;
      default:
        spdlog::debug("OMPL: {}", text);
    }
  }
};

void routeOmplOutput() {
  static std::once_flag once;
  std::call_once(once, [] {
    static SpdlogOutput output;
    ompl::msg::useOutputHandler(&output);
    ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
  });
}

// Uniform SE(2) samples from a generator of its own, so a transit depends on its seed only.
class SeededSe2Sampler final : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, std::uint32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }
  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::SE2StateSpace>()->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.uniformReal(b.low[0], b.high[0]), rng_.uniformReal(b.low[1], b.high[1]));
    s->setYaw(rng_.uniformReal(-M_PI, M_PI));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(n->getX() + rng_.uniformReal(-distance, distance),
             n->getY() + rng_.uniformReal(-distance, distance));
    s->setYaw(n->getYaw() + rng_.uniformReal(-distance, distance));
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override {
    const auto* n = mean->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setXY(rng_.gaussian(n->getX(), stdDev), rng_.gaussian(n->getY(), stdDev));
    s->setYaw(rng_.gaussian(n->getYaw(), stdDev));
    space_->enforceBounds(state);
  }
};

Pose2 poseOf(const ob::State* state) {
  const auto* s = state->as<ob::SE2StateSpace::StateType>();
  return Pose2(s->getX(), s->getY(), s->getYaw());
}

void setState(ob::State* state, const Pose2& X) {
  auto* s = state->as<ob::SE2StateSpace::StateType>();
  s->setXY(X.translation().x(), X.translation().y());
  s->setYaw(X.yaw());
}

// Each waypoint joined to the farthest later one the hand reaches in a straight motion.
std::vector<Pose2> shortcut(const ob::SpaceInformation& si, const og::PathGeometric& path) {
  std::vector<Pose2> out;
  const std::size_t n = path.getStateCount();
  std::size_t i = 0;
  out.push_back(poseOf(path.getState(0)));
  while (i + 1 < n) {
    std::size_t j = n - 1;
    while (j > i + 1 && !si.checkMotion(path.getState(i), path.getState(j))) --j;
    out.push_back(poseOf(path.getState(j)));
    i = j;
  }
  return out;
}

}  // namespace

double Transit::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    total += (waypoints[i].translation() - waypoints[i - 1].translation()).norm();
  }
  return total;
}

WorldRect transitBounds(const PlanningContext& context, const std::vector<Pose2>& extra) {
  Aabb box;
  for (std::size_t i = 0; i < context.scene().obstacles.size(); ++i) {
    box.extend(context.obstacleRegion(i).bounds());
  }
  for (std::size_t i = 0; i < context.scene().objects.size(); ++i) {
    for (std::size_t k = 0; k < context.samplesOf(i).size(); ++k) {
      box.extend(context.objectRegion(i, k).bounds());
    }
  }
  for (const Pose2& X : extra) box.extend(Aabb{X.translation(), X.translation()});
  const double grow = detail::handReach(context) + 0.05;
  return WorldRect{box.min - Vec2::Constant(grow), box.max + Vec2::Constant(grow)};
}

bool handIsClear(const PlanningContext& context, const Pose2& X_WH, double clearance,
                 const WorldRect& bounds) {
  if (!bounds.contains(X_WH.translation())) return false;
  return handKeepsClearance(context, X_WH, clearance);
}

Transit planTransit(const PlanningContext& context, const TransitRequest& request) {
  routeOmplOutput();
  Transit out;
  auto describe = [&](const Pose2& X, const char* which) {
    const HandClearance c = handClearance(context, X, request.clearance);
    if (!request.bounds.contains(X.translation())) {
      return fmt::format("the hand's {} pose is outside the workspace", which);
    }
    return fmt::format("the hand's {} pose is within {:.1f} mm of '{}' (clearance {:.1f} mm)",
                       which, c.distance * 1e3, c.nearest, request.clearance * 1e3);
  };
  if (!handIsClear(context, request.X_WH_from, request.clearance, request.bounds)) {
    out.failure = describe(request.X_WH_from, "start");
    return out;
  }
  if (!handIsClear(context, request.X_WH_to, request.clearance, request.bounds)) {
    out.failure = describe(request.X_WH_to, "goal");
    return out;
  }

  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, request.bounds.min.x());
  bounds.setLow(1, request.bounds.min.y());
  bounds.setHigh(0, request.bounds.max.x());
  bounds.setHigh(1, request.bounds.max.y());
  space->setBounds(bounds);
  const auto seed = static_cast<std::uint32_t>(request.seed ^ (request.seed >> 32));
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSe2Sampler>(s, seed);
  });
  og::SimpleSetup setup(space);
  setup.setStateValidityChecker([&](const ob::State* state) {
    return handIsClear(context, poseOf(state), request.clearance, request.bounds);
  });
  // Checked every kResolution of the state space's distance: between two checks the hand's
  // footprint moves at most about that far, so it keeps at least the clearance less half of it.
  const double extent = space->getMaximumExtent();
  setup.getSpaceInformation()->setStateValidityCheckingResolution(kResolution / extent);
  // The same answers as OMPL's discrete check, with the states skipped that the clearance
  // measured at an earlier one already proves clear.
  setup.getSpaceInformation()->setMotionValidator(
      std::make_shared<detail::ClearanceMotionValidator>(setup.getSpaceInformation(), context,
                                                         request.clearance, request.bounds,
                                                         detail::handReach(context)));
  ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
  setState(start.get(), request.X_WH_from);
  setState(goal.get(), request.X_WH_to);
  setup.setStartAndGoalStates(start, goal);
  setup.getSpaceInformation()->setup();
  const auto& si = *setup.getSpaceInformation();
  if (si.checkMotion(start.get(), goal.get())) {
    out.found = true;
    out.waypoints = {request.X_WH_from, request.X_WH_to};
    return out;
  }
  auto planner = std::make_shared<og::RRTConnect>(setup.getSpaceInformation());
  planner->setRange(0.2);
  setup.setPlanner(planner);
  setup.setup();
  int iterations = 0;
  const TerminationCondition stop = request.stop;
  const int maxIterations = request.maxIterations;
  const ob::PlannerTerminationCondition ptc([&] { return ++iterations > maxIterations || stop(); });
  const ob::PlannerStatus status = setup.solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.failure = stop() ? "the time budget ran out while planning the transit"
                         : fmt::format(
                               "no collision-free motion found in {} RRTConnect "
                               "iterations (clearance {:.1f} mm)",
                               maxIterations, request.clearance * 1e3);
    return out;
  }
  spdlog::debug("transit: RRTConnect found a motion in {} iterations", iterations);
  out.found = true;
  out.waypoints = shortcut(si, setup.getSolutionPath());
  out.waypoints.front() = request.X_WH_from;
  out.waypoints.back() = request.X_WH_to;
  return out;
}

}  // namespace clutterplan
