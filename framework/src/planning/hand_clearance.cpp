#include "clutterplan/planning/hand_clearance.hpp"

#include <vector>

namespace clutterplan {
namespace {

// What a broad-phase id of the context's static grid stands for.
struct Footprint {
  const RoundedConvex& region;
  const std::string& name;
  std::optional<std::size_t> object;
};

Footprint footprintOf(const PlanningContext& context, int id) {
  if (id < context.obstacleCount()) {
    const auto i = static_cast<std::size_t>(id);
    return {context.obstacleRegion(i), context.scene().obstacles[i].name, std::nullopt};
  }
  const auto ref = context.sampleOfId(id);
  return {context.objectRegion(ref.object, ref.sample), context.scene().objects[ref.object].name,
          ref.object};
}

// The nearest footprint to `region` within out.distance, `ids` a reusable broad-phase buffer.
void nearestTo(const PlanningContext& context, const RoundedConvex& region,
               std::optional<std::size_t> ignored, std::vector<int>& ids, HandClearance& out) {
  Aabb box = region.bounds();
  box.min -= Vec2::Constant(out.distance);
  box.max += Vec2::Constant(out.distance);
  context.staticGrid().query(box, ids);
  for (int id : ids) {
    const Footprint other = footprintOf(context, id);
    if (ignored && other.object == ignored) continue;
    const double distance = separation(region, other.region);
    if (distance >= out.distance) continue;
    out.distance = distance;
    out.nearest = other.name;
    out.nearestObject = other.object;
  }
}

}  // namespace

HandClearance footprintClearance(const PlanningContext& context, const RoundedConvex& region,
                                 double upTo, std::optional<std::size_t> ignored) {
  HandClearance out;
  out.distance = upTo;
  std::vector<int> ids;
  nearestTo(context, region, ignored, ids, out);
  return out;
}

HandClearance handClearance(const PlanningContext& context, const Pose2& X_WH, double upTo,
                            std::optional<std::size_t> ignored) {
  HandClearance out;
  out.distance = upTo;
  std::vector<int> ids;  // one buffer for every part: transits call this for every state
  for (const auto& part : context.handOutlines()) {
    nearestTo(context, part.outline.placed(X_WH * part.X_HS), ignored, ids, out);
  }
  return out;
}

bool handKeepsClearance(const PlanningContext& context, const Pose2& X_WH, double clearance) {
  std::vector<int> ids;
  for (const auto& part : context.handOutlines()) {
    const RoundedConvex region = part.outline.placed(X_WH * part.X_HS);
    Aabb box = region.bounds();
    box.min -= Vec2::Constant(clearance);
    box.max += Vec2::Constant(clearance);
    context.staticGrid().query(box, ids);
    for (int id : ids) {
      if (separation(region, footprintOf(context, id).region) < clearance) return false;
    }
  }
  return true;
}

bool handOverlaps(const PlanningContext& context, const Pose2& X_WH, double tolerance) {
  std::vector<int> ids;
  for (const auto& part : context.handOutlines()) {
    const RoundedConvex region = part.outline.placed(X_WH * part.X_HS);
    context.staticGrid().query(region.bounds(), ids);
    for (int id : ids) {
      if (overlapsDeeperThan(region, footprintOf(context, id).region, tolerance)) return true;
    }
  }
  return false;
}

}  // namespace clutterplan
