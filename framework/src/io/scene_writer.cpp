#include "clutterplan/io/scene_writer.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace clutterplan {
namespace {

// Shortest text that reads back to the same double.
std::string number(double value) { return fmt::format("{}", value); }

void emitNumbers(YAML::Emitter& out, std::initializer_list<double> values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (double v : values) out << number(v);
  out << YAML::EndSeq;
}

void emitPose(YAML::Emitter& out, const Pose2& X) {
  emitNumbers(out, {X.x(), X.y(), X.yawDegrees()});
}

void emitShape(YAML::Emitter& out, const Shape& shape) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value
      << toString(shape.type());
  if (const auto* box = shape.asBox()) {
    out << YAML::Key << "size" << YAML::Value;
    emitNumbers(out, {box->size().x(), box->size().y()});
  } else if (const auto* circle = shape.asCircle()) {
    out << YAML::Key << "radius" << YAML::Value << number(circle->radius());
  } else if (const auto* polygon = shape.asPolygon()) {
    out << YAML::Key << "points" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& p : polygon->vertices()) emitNumbers(out, {p.x(), p.y()});
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

void emitHand(YAML::Emitter& out, const Hand& hand) {
  if (hand.presetName() != "custom") {
    out << hand.presetName();
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  if (const auto* g = hand.gripper()) {
    out << YAML::Key << "type" << YAML::Value << "gripper";
    out << YAML::Key << "opening" << YAML::Value << number(g->opening);
    out << YAML::Key << "finger_length" << YAML::Value << number(g->fingerLength);
    out << YAML::Key << "finger_width" << YAML::Value << number(g->fingerWidth);
    out << YAML::Key << "palm_depth" << YAML::Value << number(g->palmDepth);
    out << YAML::Key << "height" << YAML::Value << number(g->height);
  } else if (const auto* p = hand.pusher()) {
    out << YAML::Key << "type" << YAML::Value << "pusher";
    out << YAML::Key << "shape" << YAML::Value;
    emitShape(out, p->shape);
  }
  out << YAML::EndMap;
}

void emitRange(YAML::Emitter& out, const SampleRange& range) {
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "from" << YAML::Value << number(range.from);
  out << YAML::Key << "to" << YAML::Value << number(range.to);
  out << YAML::Key << "step" << YAML::Value << number(range.step);
  out << YAML::EndMap;
}

// [x_min, y_min, x_max, y_max], as the loader reads rectangles.
void emitRect(YAML::Emitter& out, const WorldRect& r) {
  out << YAML::Flow << YAML::BeginSeq << number(r.min.x()) << number(r.min.y()) << number(r.max.x())
      << number(r.max.y()) << YAML::EndSeq;
}

// planner.task, only where it differs from the defaults (scenes that never set it stay as they
// were written).
void emitTask(YAML::Emitter& out, const TaskSettings& task) {
  const TaskSettings defaults;
  const bool isDefault = task.maxActions == defaults.maxActions &&
                         task.timeBudgetS == defaults.timeBudgetS &&
                         task.primitives == defaults.primitives && !task.restPose &&
                         task.transitClearance == defaults.transitClearance &&
                         task.pushClearance == defaults.pushClearance && !task.placeRegion;
  if (isDefault) return;
  out << YAML::Key << "task" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_actions" << YAML::Value << task.maxActions;
  out << YAML::Key << "time_budget_s" << YAML::Value << number(task.timeBudgetS);
  out << YAML::Key << "primitives" << YAML::Value << YAML::Flow << task.primitives;
  if (task.restPose) {
    out << YAML::Key << "rest_pose" << YAML::Value;
    emitPose(out, *task.restPose);
  }
  out << YAML::Key << "transit_clearance" << YAML::Value << number(task.transitClearance);
  out << YAML::Key << "push_clearance" << YAML::Value << number(task.pushClearance);
  if (const auto& r = task.placeRegion) {
    out << YAML::Key << "place_region" << YAML::Value;
    emitRect(out, *r);
  }
  out << YAML::EndMap;
}

}  // namespace

std::string sceneToYaml(const Scene& scene) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scene.name;
  out << YAML::Key << "support" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "friction" << YAML::Value << number(scene.support.friction);
  if (const auto& e = scene.support.extent) {
    out << YAML::Key << "extent" << YAML::Value;
    emitRect(out, *e);
  }
  out << YAML::EndMap;
  out << YAML::Key << "hand" << YAML::Value;
  emitHand(out, scene.hand);
  out << YAML::Key << "physics" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "hand_object_friction" << YAML::Value
      << number(scene.physics.handObjectFriction);
  out << YAML::Key << "pressure" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (auto p : scene.physics.pressure) out << toString(p);
  out << YAML::EndSeq << YAML::EndMap;

  out << YAML::Key << "objects" << YAML::Value << YAML::BeginSeq;
  for (const auto& o : scene.objects) {
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << o.name;
    out << YAML::Key << "shape" << YAML::Value;
    emitShape(out, o.replayShape());  // as given; the loader simplifies it again
    out << YAML::Key << "pose" << YAML::Value;
    emitPose(out, o.X_WO);
    if (o.target) out << YAML::Key << "target" << YAML::Value << true;
    if (o.uncertainty) {
      out << YAML::Key << "uncertainty" << YAML::Value;
      emitNumbers(
          out, {o.uncertainty->sigmaX, o.uncertainty->sigmaY, radToDeg(o.uncertainty->sigmaYaw)});
    }
    if (o.friction) out << YAML::Key << "friction" << YAML::Value << number(*o.friction);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  if (!scene.obstacles.empty()) {
    out << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
    for (const auto& o : scene.obstacles) {
      out << YAML::BeginMap;
      out << YAML::Key << "name" << YAML::Value << o.name;
      out << YAML::Key << "shape" << YAML::Value;
      emitShape(out, o.replayShape());
      out << YAML::Key << "pose" << YAML::Value;
      emitPose(out, o.X_WO);
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }

  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "approach_deg" << YAML::Value;
  emitRange(out, scene.planner.approachDeg);
  out << YAML::Key << "lateral_offset" << YAML::Value;
  emitRange(out, scene.planner.lateralOffset);
  out << YAML::Key << "uncertainty_samples" << YAML::Value << scene.planner.uncertaintySamples;
  out << YAML::Key << "seed" << YAML::Value << scene.planner.seed;
  out << YAML::Key << "primitive" << YAML::Value << scene.planner.primitive;
  if (!scene.planner.params.empty()) {
    out << YAML::Key << "params" << YAML::Value << YAML::BeginMap;
    for (const auto& [primitive, values] : scene.planner.params) {
      out << YAML::Key << primitive << YAML::Value << YAML::Flow << YAML::BeginMap;
      for (const auto& [name, raw] : values) {
        out << YAML::Key << name << YAML::Value;
        if (raw.quoted) {
          out << YAML::DoubleQuoted << raw.text;
        } else {
          out << raw.text;
        }
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  emitTask(out, scene.planner.task);
  out << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace clutterplan
