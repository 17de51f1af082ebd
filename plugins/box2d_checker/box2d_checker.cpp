#include "box2d_checker.hpp"

namespace clutterplan::box2d {

std::vector<ParameterDecl> Box2dChecker::parameters() const {
  const Box2dSettings defaults;
  return {
      ParameterDecl::real("rate_hz", defaults.rateHz, 240.0, 960.0,
                          "Simulation steps per second [Hz]."),
      ParameterDecl::real("hand_speed", defaults.handSpeed, 0.001, 0.02,
                          "Hand speed along the push [m/s]; at most 2 cm/s keeps the replay quasi-static."),
      ParameterDecl::real("closing_speed", defaults.closingSpeed, 0.001, 0.02,
                          "Speed of each finger while the gripper closes [m/s]."),
      ParameterDecl::integer("velocity_iterations", defaults.velocityIterations, 8, 100,
                             "Box2D velocity iterations per step."),
      ParameterDecl::integer("position_iterations", defaults.positionIterations, 3, 100,
                             "Box2D position iterations per step."),
      ParameterDecl::real("settle_time", defaults.settleTime, 0.0, 2.0,
                          "Time simulated after the fingers stop, before poses are read [s]."),
  };
}

Box2dSettings Box2dChecker::settingsFrom(const ParameterSet& parameters) {
  Box2dSettings settings;
  settings.rateHz = parameters.getDouble("rate_hz");
  settings.handSpeed = parameters.getDouble("hand_speed");
  settings.closingSpeed = parameters.getDouble("closing_speed");
  settings.velocityIterations = static_cast<int>(parameters.getInt("velocity_iterations"));
  settings.positionIterations = static_cast<int>(parameters.getInt("position_iterations"));
  settings.settleTime = parameters.getDouble("settle_time");
  return settings;
}

ReplayResult Box2dChecker::replay(const Scene& scene, const ParameterSet& parameters,
                                  const ReplayRequest& request) const {
  return replayInBox2d(scene, request, settingsFrom(parameters));
}

}  // namespace clutterplan::box2d
