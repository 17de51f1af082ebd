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

}  // namespace

HandClearance footprintClearance(const PlanningContext& context, const RoundedConvex& region,
                                 double upTo, std::optional<std::size_t> ignored) {
  HandClearance out;
  out.distance = upTo;
  Aabb box = region.bounds();
  box.min -= Vec2::Constant(upTo);
  box.max += Vec2::Constant(upTo);
  std::vector<int> ids;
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
  return out;
}

HandClearance handClearance(const PlanningContext& context, const Pose2& X_WH, double upTo,
                            std::optional<std::size_t> ignored) {
  HandClearance out;
  out.distance = upTo;
  for (const auto& part : context.handOutlines()) {
    HandClearance c =
        footprintClearance(context, part.outline.placed(X_WH * part.X_HS), out.distance, ignored);
    if (c.distance < out.distance) out = std::move(c);
  }
  return out;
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
