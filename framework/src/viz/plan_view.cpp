// The viewer's data: the whole plan sampled into frames (the hand's pose and state, and every
// object's pose on every track: one per pressure distribution as predicted, one per distribution
// as the checker replays it), written as JSON into the page of view_page.cpp.
#include "clutterplan/viz/plan_view.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/io/scene_json.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/grasp_check.hpp"
#include "clutterplan/scene/task_defaults.hpp"
#include "clutterplan/viz/plan_svg.hpp"
#include "clutterplan/viz/push_svg.hpp"
#include "viz/view_page.hpp"

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kPushSpacing = 0.005;  // hand travel between frames of a push [m]
constexpr double kMoveSpacing = 0.01;   // between frames of a transit or carry [m]
constexpr double kTurnSpacing = 0.05;   // ... or of its turn [rad]
constexpr int kHoldFrames = 6;          // frames showing the fingers closed, an object set down
constexpr int kOutlineSegments = 48;    // vertices of a circle's outline
constexpr std::size_t kNoObject = static_cast<std::size_t>(-1);

double round4(double v) { return std::round(v * 1e4) / 1e4; }
Json poseJson(const Pose2& X) { return {round4(X.x()), round4(X.y()), round4(X.yaw())}; }

Json outlineJson(const Shape& shape, const Pose2& X_FS) {
  Json points = Json::array();
  for (const Vec2& p : shape.polygonApproximation(kOutlineSegments)) {
    const Vec2 q = X_FS * p;
    points.push_back({round4(q.x()), round4(q.y())});
  }
  return points;
}

Pose2 interpolate(const Pose2& a, const Pose2& b, double u) {
  const double turn = std::remainder(b.yaw() - a.yaw(), 2.0 * M_PI);
  return Pose2(a.translation() + u * (b.translation() - a.translation()), a.yaw() + u * turn);
}

// One way the objects move: predicted under one pressure distribution, or the checker's replay.
struct Track {
  std::string name;
  std::string kind;  // "predicted" or "replay"
  PressureDistribution pressure;
  Scene scene;  // the objects where this track has them now, physics.pressure = {pressure}
  Json poses = Json::array();  // per frame: per object [x, y, yaw]
};

class Timeline {
 public:
  Timeline(const Scene& scene, const ObjectPushModel& model,
           const std::optional<ViewReplay>& replay)
      : scene_(scene), model_(model), replay_(replay) {
    for (const PressureDistribution p : scene.physics.pressure) addTrack("predicted", p);
    if (replay) {
      for (const PressureDistribution p : scene.physics.pressure) addTrack("replay", p);
    }
  }

  void start(const Pose2& X_WH, const std::string& label) {
    hand_ = X_WH;
    frame(label);
  }

  // The hand alone from where it is to X_WH, the held object with it.
  void moveTo(const Pose2& X_WH, const std::string& label) {
    const Pose2 from = hand_;
    const double length = (X_WH.translation() - from.translation()).norm();
    const double turn = std::abs(std::remainder(X_WH.yaw() - from.yaw(), 2.0 * M_PI));
    const int n = std::max(
        1, static_cast<int>(std::ceil(std::max(length / kMoveSpacing, turn / kTurnSpacing))));
    for (int i = 1; i <= n; ++i) {
      hand_ = interpolate(from, X_WH, static_cast<double>(i) / n);
      travel_ += length / n;
      carryHeld();
      frame(label);
    }
  }

  // A push of the open hand from X_WH0 over `distance`, every track predicting (or replaying)
  // its objects from where that track has them.
  void push(const Pose2& X_WH0, double distance, const std::string& label) {
    if ((X_WH0.translation() - hand_.translation()).norm() > 1e-9) moveTo(X_WH0, label);
    ScenePushRequest request;
    request.X_WH0 = X_WH0;
    request.distance = distance;
    std::vector<ScenePushPrediction> predictions;
    for (auto& track : tracks_) {
      predictions.push_back(
          track.kind == "predicted"
              ? predictScenePush(track.scene, request, model_)
              : replayScenePush(*replay_->checker, *replay_->parameters, track.scene, request));
    }
    const int n = std::max(1, static_cast<int>(std::ceil(distance / kPushSpacing)));
    for (int i = 1; i <= n; ++i) {
      const double s = distance * static_cast<double>(i) / n;
      hand_ = Pose2(X_WH0.translation() + s * X_WH0.xAxis(), X_WH0.yaw());
      for (std::size_t t = 0; t < tracks_.size(); ++t) {
        for (const auto& object : predictions[t].objects) {
          tracks_[t].scene.objects[object.objectIndex].X_WO = poseAtTravel(object.trajectory_W, s);
        }
      }
      travel_ += distance / n;
      frame(label);
    }
  }

  void close(std::size_t heldObject, const std::string& label) {
    closed_ = true;
    held_ = heldObject;
    heldInHand_.clear();
    for (const auto& track : tracks_) {
      heldInHand_.push_back(hand_.inverse() * track.scene.objects[heldObject].X_WO);
    }
    for (int i = 0; i < kHoldFrames; ++i) frame(label);
  }

  void open(const std::string& label) {
    closed_ = false;
    held_ = kNoObject;
    for (int i = 0; i < kHoldFrames; ++i) frame(label);
  }

  Json json() const {
    Json out;
    out["hand"] = handJson_;
    out["closed"] = closedJson_;
    out["held"] = heldJson_;
    out["travel"] = travelJson_;
    out["label"] = labelJson_;
    out["labels"] = labels_;
    Json tracks = Json::array();
    for (const auto& t : tracks_) {
      tracks.push_back({{"name", t.name},
                        {"kind", t.kind},
                        {"pressure", toString(t.pressure)},
                        {"colour", pressureColour(t.pressure)},
                        {"poses", t.poses}});
    }
    out["tracks"] = std::move(tracks);
    return out;
  }

 private:
  void addTrack(const std::string& kind, PressureDistribution p) {
    Track track{kind == "predicted" ? std::string("predicted, ") + toString(p)
                                    : replay_->checker->name() + " replay, " + toString(p),
                kind, p, scene_};
    track.scene.physics.pressure = {p};
    tracks_.push_back(std::move(track));
  }

  void carryHeld() {
    if (held_ == kNoObject) return;
    for (std::size_t t = 0; t < tracks_.size(); ++t) {
      tracks_[t].scene.objects[held_].X_WO = hand_ * heldInHand_[t];
    }
  }

  void frame(const std::string& label) {
    if (labels_.empty() || labels_.back() != label) labels_.push_back(label);
    handJson_.push_back(poseJson(hand_));
    closedJson_.push_back(closed_ ? 1 : 0);
    heldJson_.push_back(held_ == kNoObject ? -1 : static_cast<long>(held_));
    travelJson_.push_back(round4(travel_));
    labelJson_.push_back(labels_.size() - 1);
    for (auto& track : tracks_) {
      Json poses = Json::array();
      for (const auto& o : track.scene.objects) poses.push_back(poseJson(o.X_WO));
      track.poses.push_back(std::move(poses));
    }
  }

  const Scene& scene_;
  const ObjectPushModel& model_;
  std::optional<ViewReplay> replay_;
  std::vector<Track> tracks_;
  Pose2 hand_;
  bool closed_ = false;
  std::size_t held_ = kNoObject;
  std::vector<Pose2> heldInHand_;  // per track: X_HO of the held object
  double travel_ = 0.0;            // hand travel so far, transits and carries included [m]
  Json handJson_ = Json::array(), closedJson_ = Json::array(), heldJson_ = Json::array(),
       travelJson_ = Json::array(), labelJson_ = Json::array();
  std::vector<std::string> labels_;
};

void playTask(Timeline& timeline, const Scene& scene, const TaskPlan& plan) {
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const TaskStep& step = plan.steps[i];
    const PlannedAction& a = step.action;
    const std::string what = fmt::format("step {} of {}: {} '{}'", i + 1, plan.steps.size(),
                                         a.primitive, scene.objects[a.candidate.object].name);
    if (i == 0) timeline.start(step.transit.empty() ? a.X_WH_start : step.transit.front(), what);
    for (const Pose2& waypoint : step.transit) timeline.moveTo(waypoint, what + ", transit");
    timeline.push(a.X_WH_start, a.pushDistance, what + ", push");
    if (i + 1 == plan.steps.size()) {
      timeline.close(a.candidate.object, what + ", the fingers close: grasped");
    } else if (a.X_WH_place) {
      timeline.close(a.candidate.object, what + ", picked");
      for (std::size_t w = 0; w < step.carry.size(); ++w) {
        timeline.moveTo(step.carry[w],
                        what + (w == 0 ? ", carried above the scene" : ", back to rest"));
        if (w == 0) timeline.open(what + ", set down");
      }
    } else if (step.backOut > 0) {
      const Pose2 end = a.X_WH_end();
      timeline.moveTo(Pose2(end.translation() - step.backOut * end.xAxis(), end.yaw()),
                      what + ", back out");
    }
  }
}

Json handJson(const Hand& hand) {
  Json parts = Json::array();
  for (const auto& part : hand.parts()) {
    parts.push_back(
        {{"name", part.name}, {"outline", outlineJson(part.placed.shape, part.placed.X_PS)}});
  }
  return {{"preset", hand.presetName()}, {"gripper", hand.isGripper()}, {"parts", parts}};
}

Json candidatesJson(const Scene& scene, const PlanResult& result) {
  Json out = Json::array();
  for (const auto& e : result.evaluations) {
    const auto [tail, tip] = candidateArrow(scene, e);
    out.push_back(
        {{"tail", {round4(tail.x()), round4(tail.y())}},
         {"tip", {round4(tip.x()), round4(tip.y())}},
         {"feasible", e.feasible},
         {"code", e.feasible ? "feasible" : e.reasonCode},
         {"colour", reasonColour(e.reasonCode)},
         {"text",
          fmt::format("approach {:g} deg, offset {:g} m: {}", e.action.candidate.approachDeg,
                      e.action.candidate.lateralOffset, e.feasible ? "feasible" : e.reason)}});
  }
  return out;
}

}  // namespace

std::string renderViewHtml(const Scene& scene, const ViewContent& content,
                           const ObjectPushModel& model, const std::optional<ViewReplay>& replay,
                           const std::string& title) {
  Timeline timeline(scene, model, replay);
  std::string kind = "scene";
  if (content.task) {
    kind = "task plan";
    playTask(timeline, scene, *content.task);
  } else if (content.grasp) {
    kind = "plan";
    const PlannedAction& a = *content.grasp;
    timeline.start(a.X_WH_start, a.primitive + ": push");
    timeline.push(a.X_WH_start, a.pushDistance, a.primitive + ": push");
    if (scene.hand.isGripper()) {
      timeline.close(scene.targetIndex(), a.primitive + ": the fingers close");
    }
  } else if (content.push) {
    kind = "push";
    timeline.start(content.push->X_WH0, "push");
    timeline.push(content.push->X_WH0, content.push->distance, "push");
  } else {
    timeline.start(scene.planner.task.restPose.value_or(defaultRestPose(scene)), "the scene");
  }
  Json data;
  data["title"] = title;
  data["kind"] = kind;
  data["scene"] = Json::parse(sceneToJson(scene));
  Json objects = Json::array();
  for (const auto& o : scene.objects) {
    objects.push_back({{"name", o.name},
                       {"target", o.target},
                       {"outline", outlineJson(o.replayShape(), Pose2())}});
  }
  data["objects"] = std::move(objects);
  Json obstacles = Json::array();
  for (const auto& o : scene.obstacles) {
    obstacles.push_back({{"name", o.name},
                         {"pose", poseJson(o.X_WO)},
                         {"outline", outlineJson(o.replayShape(), o.X_WO)}});
  }
  data["obstacles"] = std::move(obstacles);
  data["hand"] = handJson(scene.hand);
  data["frames"] = timeline.json();
  data["candidates"] =
      content.candidates ? candidatesJson(scene, *content.candidates) : Json::array();
  return detail::viewPage(data.dump());
}

}  // namespace clutterplan
