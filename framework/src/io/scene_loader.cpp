#include "clutterplan/io/scene_loader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "clutterplan/collision/planar_convex.hpp"
#include "clutterplan/core/text.hpp"
#include "clutterplan/geometry/enclosing_polygon.hpp"
#include "clutterplan/io/scene_limits.hpp"
#include "io/scene_reader.hpp"

namespace clutterplan {
namespace detail {
namespace {

// A polygon's area centroid farther than this from its frame origin (taken as the COM) is
// probably a mistake in the file, so it gets a warning [m].
constexpr double kCentroidWarningDistance = 1e-3;

std::optional<Shape> readBox(YamlContext& context, MappingReader& reader, double maxExtent) {
  auto size = reader.required("size", "[x, y] extent in metres");
  if (!size) return std::nullopt;
  auto values = readNumbers(context, *size, reader.childPath("size"), 2,
                            NumberRule::between(limits::kMinExtent, maxExtent, kMetresHint));
  if (!values) return std::nullopt;
  return Shape(Box(Vec2((*values)[0], (*values)[1])));
}

std::optional<Shape> readCircle(YamlContext& context, MappingReader& reader, double maxExtent) {
  auto radius = reader.required("radius", "radius in metres");
  if (!radius) return std::nullopt;
  auto value =
      readNumber(context, *radius, reader.childPath("radius"),
                 NumberRule::between(0.5 * limits::kMinExtent, 0.5 * maxExtent, kMetresHint));
  if (!value) return std::nullopt;
  return Shape(Circle(*value));
}

std::optional<Shape> readPolygon(YamlContext& context, MappingReader& reader, double maxExtent) {
  auto points = reader.required("points", "list of [x, y] vertices, counter-clockwise");
  if (!points) return std::nullopt;
  const std::string path = reader.childPath("points");
  std::vector<Vec2> vertices;
  bool ok = true;
  if (points->IsSequence() && points->size() > kMaxScenePolygonVertices) {
    context.error(*points, path,
                  fmt::format("a polygon may have at most {} vertices, got {}",
                              kMaxScenePolygonVertices, points->size()));
    return std::nullopt;
  }
  // A vertex farther out than the largest extent cannot belong to a footprint that small.
  const NumberRule coordinate = NumberRule::between(-maxExtent, maxExtent, kMetresHint);
  ok = readSequence(context, *points, path,
                    [&](const YAML::Node& item, const std::string& p) {
                      auto xy = readNumbers(context, item, p, 2, coordinate);
                      if (xy) {
                        vertices.emplace_back((*xy)[0], (*xy)[1]);
                      } else {
                        ok = false;
                      }
                    }) &&
       ok;
  if (!ok) return std::nullopt;
  if (auto reason = ConvexPolygon::validate(vertices)) {
    context.error(*points, path, *reason);
    return std::nullopt;
  }
  Vec2 lo = vertices.front();
  Vec2 hi = vertices.front();
  for (const Vec2& v : vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const Vec2 extent = hi - lo;
  if (extent.minCoeff() < limits::kMinExtent || extent.maxCoeff() > maxExtent) {
    context.error(*points, path,
                  fmt::format("the polygon is {:g} × {:g} m; each side of its bounding box must "
                              "be from {:g} to {:g} m ({})",
                              extent.x(), extent.y(), limits::kMinExtent, maxExtent, kMetresHint));
    return std::nullopt;
  }
  Shape shape(ConvexPolygon(std::move(vertices)));
  const Vec2 centroid = shape.centroid();
  if (centroid.norm() > kCentroidWarningDistance) {
    context.warning(points->Mark(), path,
                    fmt::format("area centroid is at ({:.4f}, {:.4f}), {:.1f} mm from the object "
                                "origin, which is taken as the centre of mass",
                                centroid.x(), centroid.y(), centroid.norm() * 1e3));
  }
  return shape;
}

std::optional<Hand> readHand(YamlContext& context, const YAML::Node& node,
                             const std::string& path) {
  if (node.IsScalar()) {
    auto name = readString(context, node, path);
    if (!name) return std::nullopt;
    if (auto preset = handPreset(*name)) return preset;
    context.error(node, path, fmt::format("unknown hand preset '{}' (known: pr2)", *name));
    return std::nullopt;
  }
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  std::optional<Hand> hand;
  if (auto type = reader.required("type", "gripper or pusher")) {
    auto typeName = readString(context, *type, reader.childPath("type"));
    if (typeName == "gripper") {
      GripperGeometry g = Hand::pr2().gripper() ? *Hand::pr2().gripper() : GripperGeometry{};
      bool ok = true;
      const std::pair<const char*, double*> fields[] = {{"opening", &g.opening},
                                                        {"finger_length", &g.fingerLength},
                                                        {"finger_width", &g.fingerWidth},
                                                        {"palm_depth", &g.palmDepth},
                                                        {"height", &g.height}};
      for (const auto& [key, field] : fields) {
        if (auto value = reader.optional(key)) {
          auto number =
              readNumber(context, *value, reader.childPath(key),
                         NumberRule::positiveUpTo(limits::kMaxGripperDimension, kMetresHint));
          ok = ok && number.has_value();
          if (number) *field = *number;
        }
      }
      if (ok) hand = Hand("custom", g);
    } else if (typeName == "pusher") {
      if (auto shapeNode = reader.required("shape", "the pusher's shape")) {
        if (auto shape = readShape(context, *shapeNode, reader.childPath("shape"),
                                   limits::kMaxObjectExtent)) {
          // The hand is planned as given: no enclosing simplification for it.
          if (shape->vertices().size() >
              static_cast<std::size_t>(RoundedConvex::kMaxOutlineVertices)) {
            context.error(
                *shapeNode, reader.childPath("shape"),
                fmt::format("a pusher polygon may have at most {} vertices, got {}",
                            RoundedConvex::kMaxOutlineVertices, shape->vertices().size()));
          } else {
            hand = Hand("custom", PusherGeometry{*shape});
          }
        }
      }
    } else if (typeName) {
      context.error(*type, reader.childPath("type"),
                    fmt::format("unknown hand type '{}' (expected gripper or pusher)", *typeName));
    }
  }
  reader.finish();
  return hand;
}

std::optional<PhysicsParams> readPhysics(YamlContext& context, const YAML::Node& node,
                                         const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  PhysicsParams physics;
  bool ok = true;
  if (auto mu = reader.optional("hand_object_friction")) {
    auto value = readNumber(context, *mu, reader.childPath("hand_object_friction"),
                            NumberRule::between(0.0, limits::kMaxFriction));
    ok = ok && value.has_value();
    if (value) physics.handObjectFriction = *value;
  }
  if (auto pressure = reader.optional("pressure")) {
    const std::string listPath = reader.childPath("pressure");
    physics.pressure.clear();
    ok = readSequence(context, *pressure, listPath,
                      [&](const YAML::Node& item, const std::string& p) {
                        auto text = readString(context, item, p);
                        if (!text) {
                          ok = false;
                          return;
                        }
                        auto parsed = pressureFromString(*text);
                        if (!parsed) {
                          context.error(item, p,
                                        fmt::format("unknown pressure distribution '{}' "
                                                    "(expected uniform, periphery or center)",
                                                    *text));
                          ok = false;
                          return;
                        }
                        for (auto existing : physics.pressure) {
                          if (existing == *parsed) {
                            context.error(item, p, fmt::format("'{}' is listed twice", *text));
                            ok = false;
                            return;
                          }
                        }
                        physics.pressure.push_back(*parsed);
                      }) &&
         ok;
    if (pressure->IsSequence() && pressure->size() == 0) {
      context.error(*pressure, listPath, "list at least one pressure distribution");
      ok = false;
    }
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return physics;
}

std::optional<SampleRange> readRange(YamlContext& context, const YAML::Node& node,
                                     const std::string& path, const char* unit, double largest) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  SampleRange range;
  bool ok = true;
  auto field = [&](const char* key, double& out, NumberRule rule) {
    auto value = reader.required(key, fmt::format("a number in {}", unit));
    if (!value) {
      ok = false;
      return;
    }
    auto number = readNumber(context, *value, reader.childPath(key), rule);
    ok = ok && number.has_value();
    if (number) out = *number;
  };
  const NumberRule bounded = NumberRule::between(-largest, largest, unit);
  field("from", range.from, bounded);
  field("to", range.to, bounded);
  field("step", range.step, NumberRule::positive());
  reader.finish();
  if (ok && range.to < range.from) {
    context.error(node, path,
                  fmt::format("'to' ({}) must not be less than 'from' ({})", range.to, range.from));
    ok = false;
  }
  if (ok && (range.to - range.from) / range.step > 1e6) {
    context.error(node, path, "more than a million samples; use a larger step");
    ok = false;
  }
  if (!ok) return std::nullopt;
  return range;
}

// planner.params: {primitive: {name: scalar, ...}, ...}, validated later against the primitive.
bool readPrimitiveParams(YamlContext& context, const YAML::Node& node, const std::string& path,
                         std::map<std::string, std::map<std::string, RawParameter>>& out) {
  MappingReader byPrimitive(context, node, path);
  if (!byPrimitive.isMapping()) return false;
  bool ok = true;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) continue;  // reported by MappingReader
    const std::string primitive = key.Scalar();
    auto values = byPrimitive.optional(primitive);
    if (!values) continue;
    MappingReader entries(context, *values, byPrimitive.childPath(primitive));
    if (!entries.isMapping()) {
      ok = false;
      continue;
    }
    for (auto jt = values->begin(); jt != values->end(); ++jt) {
      const YAML::Node name = jt->first;
      const YAML::Node value = jt->second;
      if (!name.IsScalar()) continue;
      if (!entries.optional(name.Scalar())) continue;  // a duplicate, already reported
      if (!value.IsScalar()) {
        context.error(value, entries.childPath(name.Scalar()),
                      fmt::format("expected a single value, got {}", describe(value)));
        ok = false;
        continue;
      }
      auto& slot = out[primitive][name.Scalar()];
      if (!slot.text.empty() || slot.line != 0) continue;
      slot.text = value.Scalar();
      slot.quoted = value.Tag() == "!";
      slot.file = context.file();
      slot.line = value.Mark().line + 1;
      slot.column = value.Mark().column + 1;
    }
    entries.finish();
  }
  byPrimitive.finish();
  return ok;
}

// [x_min, y_min, x_max, y_max] in the world frame, with x_max > x_min and y_max > y_min.
std::optional<WorldRect> readRect(YamlContext& context, const YAML::Node& node,
                                  const std::string& path) {
  auto values = readNumbers(
      context, node, path, 4,
      NumberRule::between(-limits::kMaxCoordinate, limits::kMaxCoordinate, kMetresHint));
  if (!values) return std::nullopt;
  if (!((*values)[2] > (*values)[0] && (*values)[3] > (*values)[1])) {
    context.error(node, path,
                  "expected [x_min, y_min, x_max, y_max] with x_max > x_min and y_max > y_min");
    return std::nullopt;
  }
  return WorldRect{Vec2((*values)[0], (*values)[1]), Vec2((*values)[2], (*values)[3])};
}

// Where `node` was written, for a diagnostic the planner makes later.
SourceLocation locationOf(const YamlContext& context, const YAML::Node& node) {
  return {context.file(), node.Mark().line + 1, node.Mark().column + 1};
}

// planner.task: the task planner's settings (docs/task-planner.md).
std::optional<TaskSettings> readTask(YamlContext& context, const YAML::Node& node,
                                     const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  TaskSettings task;
  bool ok = true;
  if (auto value = reader.optional("max_actions")) {
    auto count =
        readInteger(context, *value, reader.childPath("max_actions"), 1, limits::kMaxTaskActions);
    ok = ok && count.has_value();
    if (count) task.maxActions = static_cast<int>(*count);
  }
  if (auto value = reader.optional("time_budget_s")) {
    auto seconds = readNumber(context, *value, reader.childPath("time_budget_s"),
                              NumberRule::positiveUpTo(limits::kMaxTaskTimeBudgetS, "seconds"));
    ok = ok && seconds.has_value();
    if (seconds) task.timeBudgetS = *seconds;
  }
  if (auto value = reader.optional("transit_clearance")) {
    auto clearance =
        readNumber(context, *value, reader.childPath("transit_clearance"),
                   NumberRule::between(0.0, limits::kMaxTransitClearance, kMetresHint));
    ok = ok && clearance.has_value();
    if (clearance) task.transitClearance = *clearance;
  }
  if (auto value = reader.optional("push_clearance")) {
    auto clearance = readNumber(context, *value, reader.childPath("push_clearance"),
                                NumberRule::between(0.0, limits::kMaxPushClearance, kMetresHint));
    ok = ok && clearance.has_value();
    if (clearance) task.pushClearance = *clearance;
  }
  if (auto value = reader.optional("place_region")) {
    task.placeRegion = readRect(context, *value, reader.childPath("place_region"));
    ok = ok && task.placeRegion.has_value();
  }
  if (auto value = reader.optional("rest_pose")) {
    auto pose = readScenePose(context, *value, reader.childPath("rest_pose"));
    ok = ok && pose.has_value();
    if (pose) task.restPose = *pose;
  }
  if (auto value = reader.optional("primitives")) {
    const std::string listPath = reader.childPath("primitives");
    std::vector<std::string> names;
    ok = readSequence(context, *value, listPath,
                      [&](const YAML::Node& item, const std::string& p) {
                        auto name = readString(context, item, p);
                        if (!name) {
                          ok = false;
                          return;
                        }
                        if (std::find(names.begin(), names.end(), *name) != names.end()) {
                          context.error(item, p, fmt::format("'{}' is listed twice", *name));
                          ok = false;
                          return;
                        }
                        names.push_back(*name);
                        task.primitiveAt.push_back(locationOf(context, item));
                      }) &&
         ok;
    task.primitivesAt = locationOf(context, *value);
    if (value->IsSequence() && value->size() == 0) {
      context.error(*value, listPath, "list at least one primitive (and one that grasps)");
      ok = false;
    }
    if (ok) task.primitives = std::move(names);
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return task;
}

std::optional<PlannerParams> readPlanner(YamlContext& context, const YAML::Node& node,
                                         const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  PlannerParams params;
  bool ok = true;
  if (auto value = reader.optional("approach_deg")) {
    auto range = readRange(context, *value, reader.childPath("approach_deg"), "degrees",
                           limits::kMaxApproachDeg);
    ok = ok && range.has_value();
    if (range) params.approachDeg = *range;
  }
  if (auto value = reader.optional("lateral_offset")) {
    auto range = readRange(context, *value, reader.childPath("lateral_offset"), "metres",
                           limits::kMaxLateralOffset);
    ok = ok && range.has_value();
    if (range) params.lateralOffset = *range;
  }
  if (ok) {
    auto samples = [](const SampleRange& r) {
      return static_cast<double>(std::floor((r.to - r.from) / r.step + 1e-9)) + 1.0;
    };
    const double candidates = samples(params.approachDeg) * samples(params.lateralOffset);
    if (candidates > static_cast<double>(limits::kMaxCandidates)) {
      context.error(node, path,
                    fmt::format("approach_deg × lateral_offset make {:.0f} candidates, more than "
                                "the {} a plan may search; use larger steps",
                                candidates, limits::kMaxCandidates));
      ok = false;
    }
  }
  if (auto value = reader.optional("uncertainty_samples")) {
    auto count = readInteger(context, *value, reader.childPath("uncertainty_samples"), 0,
                             limits::kMaxUncertaintySamples);
    ok = ok && count.has_value();
    if (count) params.uncertaintySamples = static_cast<int>(*count);
  }
  if (auto value = reader.optional("primitive")) {
    auto name = readString(context, *value, reader.childPath("primitive"));
    ok = ok && name.has_value();
    if (name) params.primitive = *name;
  }
  if (auto value = reader.optional("params")) {
    ok = readPrimitiveParams(context, *value, reader.childPath("params"), params.params) && ok;
  }
  if (auto value = reader.optional("task")) {
    auto task = readTask(context, *value, reader.childPath("task"));
    ok = ok && task.has_value();
    if (task) params.task = std::move(*task);
  }
  if (auto value = reader.optional("seed")) {
    auto seed = readInteger(context, *value, reader.childPath("seed"), 0,
                            std::numeric_limits<std::int64_t>::max());
    ok = ok && seed.has_value();
    if (seed) params.seed = static_cast<std::uint64_t>(*seed);
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return params;
}

std::optional<SupportPlane> readSupport(YamlContext& context, const YAML::Node& node,
                                        const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  SupportPlane support;
  bool ok = true;
  if (auto mu = reader.optional("friction")) {
    auto value = readNumber(context, *mu, reader.childPath("friction"),
                            NumberRule::positiveUpTo(limits::kMaxFriction));
    ok = value.has_value();
    if (value) support.friction = *value;
  }
  if (auto extent = reader.optional("extent")) {
    support.extent = readRect(context, *extent, reader.childPath("extent"));
    ok = ok && support.extent.has_value();
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return support;
}

struct ObjectFields {
  std::optional<std::string> name;
  std::optional<Shape> shape;       // what the planner takes
  std::optional<Shape> givenShape;  // as written, where `shape` simplifies it
  std::optional<Pose2> pose;
  bool ok = true;
};

// A polygon with more vertices than the planner takes is planned with an enclosing
// simplification; a warning says so where it reaches further out than the tolerance.
void planFootprint(YamlContext& context, const YAML::Node& node, const std::string& path,
                   ObjectFields& fields) {
  auto planned = plannedFootprint(*fields.shape);
  if (!planned) return;
  if (planned->error > kFootprintEnclosureTolerance) {
    context.warning(
        node.Mark(), path,
        fmt::format("the planner takes at most {} vertices: this polygon of {} is planned as one "
                    "of {} that reaches {:.2f} mm outside it, more than the {:.1f} mm aimed at "
                    "(the planner is that much more cautious; Box2D replays the polygon as given)",
                    RoundedConvex::kMaxOutlineVertices, fields.shape->vertices().size(),
                    planned->shape.vertices().size(), planned->error * 1e3,
                    kFootprintEnclosureTolerance * 1e3));
  }
  fields.givenShape = std::move(fields.shape);
  fields.shape = std::move(planned->shape);
}

// Name, shape and pose, shared by objects and obstacles.
ObjectFields readCommonFields(YamlContext& context, MappingReader& reader, double maxExtent) {
  ObjectFields fields;
  if (auto name = reader.required("name", "a unique name")) {
    fields.name = readString(context, *name, reader.childPath("name"));
  }
  if (auto shape = reader.required("shape", "{type: box|circle|polygon, ...}")) {
    fields.shape = readShape(context, *shape, reader.childPath("shape"), maxExtent);
    if (fields.shape) planFootprint(context, *shape, reader.childPath("shape"), fields);
  }
  if (auto pose = reader.required("pose", "[x, y, yaw_deg] in the world frame")) {
    fields.pose = readScenePose(context, *pose, reader.childPath("pose"));
  }
  fields.ok = fields.name && fields.shape && fields.pose;
  return fields;
}

std::optional<SceneObject> readObject(YamlContext& context, const YAML::Node& node,
                                      const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  ObjectFields common = readCommonFields(context, reader, limits::kMaxObjectExtent);
  bool ok = common.ok;
  bool target = false;
  if (auto value = reader.optional("target")) {
    auto flag = readBool(context, *value, reader.childPath("target"));
    ok = ok && flag.has_value();
    target = flag.value_or(false);
  }
  std::optional<PoseUncertainty> uncertainty;
  if (auto value = reader.optional("uncertainty")) {
    const NumberRule position = NumberRule::between(0.0, limits::kMaxSigmaPosition, kMetresHint);
    auto sigmas = readNumbers(
        context, *value, reader.childPath("uncertainty"),
        {position, position, NumberRule::between(0.0, limits::kMaxSigmaYawDeg, "degrees")});
    ok = ok && sigmas.has_value();
    if (sigmas) {
      uncertainty = PoseUncertainty{(*sigmas)[0], (*sigmas)[1], degToRad((*sigmas)[2])};
    }
  }
  std::optional<double> friction;
  if (auto value = reader.optional("friction")) {
    friction = readNumber(context, *value, reader.childPath("friction"),
                          NumberRule::between(0.0, limits::kMaxFriction));
    ok = ok && friction.has_value();
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return SceneObject{*common.name, *common.shape, *common.pose,     target,
                     uncertainty,  friction,      common.givenShape};
}

std::optional<Obstacle> readObstacle(YamlContext& context, const YAML::Node& node,
                                     const std::string& path) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  ObjectFields common = readCommonFields(context, reader, limits::kMaxObstacleExtent);
  reader.finish();
  if (!common.ok) return std::nullopt;
  return Obstacle{*common.name, *common.shape, *common.pose, common.givenShape};
}

}  // namespace

namespace {

// "unknown shape type 'cylinder' (expected box, circle or polygon; a cylinder standing on the
// support is a circle: {type: circle, radius: R})".
std::string unknownShapeTypeMessage(const std::string& type) {
  std::string hint;
  for (const char* round : {"cylinder", "cyl", "disc", "disk", "sphere", "ball", "can", "round"}) {
    if (type == round) hint = "; a footprint that is round is a circle: {type: circle, radius: R}";
  }
  for (const char* square : {"rectangle", "rect", "square", "cuboid", "cube", "block"}) {
    if (type == square) hint = "; a rectangular footprint is a box: {type: box, size: [x, y]}";
  }
  if (hint.empty()) {
    if (auto guess = closestMatch(type, {"box", "circle", "polygon"})) {
      hint = fmt::format("; did you mean '{}'?", *guess);
    }
  }
  return fmt::format("unknown shape type '{}' (expected box, circle or polygon{})", type, hint);
}

// The first tab in a line's indentation, which YAML forbids, as a mark; null if there is none.
YAML::Mark indentationTab(const std::string& text) {
  YAML::Mark mark;
  bool inIndentation = true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++mark.line;
      mark.column = 0;
      inIndentation = true;
      continue;
    }
    if (inIndentation && c == '\t') {
      mark.pos = static_cast<int>(i);
      return mark;
    }
    if (c != ' ') inIndentation = false;
    ++mark.column;
  }
  return YAML::Mark::null_mark();
}

}  // namespace

std::optional<Shape> readShape(YamlContext& context, const YAML::Node& node,
                               const std::string& path, double maxExtent) {
  MappingReader reader(context, node, path);
  if (!reader.isMapping()) return std::nullopt;
  std::optional<Shape> shape;
  if (auto type = reader.required("type", "box, circle or polygon")) {
    auto typeName = readString(context, *type, reader.childPath("type"));
    if (typeName == "box") {
      shape = readBox(context, reader, maxExtent);
    } else if (typeName == "circle") {
      shape = readCircle(context, reader, maxExtent);
    } else if (typeName == "polygon") {
      shape = readPolygon(context, reader, maxExtent);
    } else if (typeName) {
      context.error(*type, reader.childPath("type"), unknownShapeTypeMessage(*typeName));
      reader.acceptAll();  // its other keys belong to a type we do not know: no more errors
    }
  }
  reader.finish();
  return shape;
}

namespace {

// `uncertainty:` does nothing while planner.uncertainty_samples is 0: say so where it is written
// (a warning: the scene plans, on the nominal poses only).
void warnIfUncertaintyIsIgnored(YamlContext& context, const Scene& scene) {
  if (scene.planner.uncertaintySamples > 0) return;
  int uncertain = 0;
  std::size_t first = 0;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].uncertainty) continue;
    if (uncertain++ == 0) first = i;
  }
  if (uncertain == 0) return;
  const std::string path = fmt::format("objects[{}].uncertainty", first);
  context.warning(context.markOf(path), path,
                  fmt::format("ignored: planner.uncertainty_samples is 0 (the default), so the "
                              "plan uses the nominal poses only; set it (e.g. 10) to plan for "
                              "{} uncertain object{}",
                              uncertain, uncertain == 1 ? "" : "s"));
}

}  // namespace

std::optional<Scene> readSceneBody(YamlContext& context, MappingReader& root,
                                   const std::string& defaultName) {
  Scene scene;
  bool ok = true;
  scene.name = defaultName;
  if (auto name = root.optional("name")) {
    auto text = readString(context, *name, "name");
    ok = ok && text.has_value();
    if (text) scene.name = *text;
  }
  if (auto support = root.optional("support")) {
    auto value = readSupport(context, *support, "support");
    ok = ok && value.has_value();
    if (value) scene.support = *value;
  }
  if (auto hand = root.optional("hand")) {
    auto value = readHand(context, *hand, "hand");
    ok = ok && value.has_value();
    if (value) scene.hand = *value;
  }
  if (auto physics = root.optional("physics")) {
    auto value = readPhysics(context, *physics, "physics");
    ok = ok && value.has_value();
    if (value) scene.physics = *value;
  }
  // Every item of a list read with `read` into `out`; too long a list is refused before its
  // items are read (each costs a validation).
  auto readList = [&](const YAML::Node& list, const char* what, std::size_t most, auto read,
                      auto& out) {
    if (list.IsSequence() && list.size() > most) {
      context.error(list, what,
                    fmt::format("a scene may have at most {} {}, got {}", most, what, list.size()));
      return false;
    }
    bool all = true;
    all = readSequence(context, list, what,
                       [&](const YAML::Node& item, const std::string& path) {
                         auto value = read(context, item, path);
                         if (value) {
                           out.push_back(std::move(*value));
                         } else {
                           all = false;
                         }
                       }) &&
          all;
    return all;
  };
  if (auto objects =
          root.required("objects", "a list of movable objects, one of them the target")) {
    ok = readList(*objects, "objects", limits::kMaxObjects, readObject, scene.objects) && ok;
  } else {
    ok = false;
  }
  if (auto obstacles = root.optional("obstacles")) {
    ok = readList(*obstacles, "obstacles", limits::kMaxObstacles, readObstacle, scene.obstacles) &&
         ok;
  }
  if (auto planner = root.optional("planner")) {
    auto value = readPlanner(context, *planner, "planner");
    ok = ok && value.has_value();
    if (value) scene.planner = *value;
  }
  // Semantic checks need every object; with a broken object they would mislead (e.g. "no
  // target" when the target's entry failed to parse).
  if (!ok) return std::nullopt;
  bool valid = true;
  for (const auto& problem : validateScene(scene)) {
    context.error(context.markOf(problem.path), problem.path, problem.message);
    valid = false;
  }
  if (!valid) return std::nullopt;
  warnIfUncertaintyIsIgnored(context, scene);
  return scene;
}

std::optional<YAML::Node> parseYaml(YamlContext& context, const std::string& text) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull() && root.Mark().line < 0) {  // no document at all, not an explicit null
      context.error(YAML::Mark(), "",
                    "the file holds no YAML document (it is empty, or only whitespace and "
                    "comments): expected a mapping of scene keys (name, objects, ...)");
      return std::nullopt;
    }
    return root;
  } catch (const YAML::ParserException& e) {
    const YAML::Mark tab = indentationTab(text);
    if (!tab.is_null() && tab.line <= e.mark.line) {  // the likely cause, where it is
      context.error(tab, "",
                    fmt::format("a tab in the indentation: YAML indents with spaces only "
                                "(the parser then stopped at line {}: {})",
                                e.mark.line + 1, e.msg));
    } else {
      context.error(e.mark, "", fmt::format("YAML syntax error: {}", e.msg));
    }
  } catch (const YAML::Exception& e) {
    context.error(e.mark, "", fmt::format("cannot read YAML: {}", e.msg));
  }
  return std::nullopt;
}

std::optional<std::string> readFileText(YamlContext& context, const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    context.error(YAML::Mark::null_mark(), "",
                  std::filesystem::exists(file, ec) ? "not a regular file" : "no such file");
    return std::nullopt;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    context.error(YAML::Mark::null_mark(), "", "cannot read the file");
    return std::nullopt;
  }
  return text.str();
}

void readSceneDocument(
    const std::string& yaml, const std::string& displayName, const std::string& fallbackName,
    Diagnostics& diagnostics,
    const std::function<void(YamlContext&, MappingReader&, std::optional<Scene>&)>& readExtra) {
  YamlContext context(displayName, diagnostics);
  auto root = parseYaml(context, yaml);
  if (root) {
    MappingReader reader(context, *root, "");
    if (reader.isMapping()) {
      const std::string stem = std::filesystem::path(displayName).stem().string();
      auto scene = readSceneBody(context, reader, stem.empty() ? fallbackName : stem);
      readExtra(context, reader, scene);
      reader.finish();
    }
  }
  diagnostics.sortByLocation();
}

}  // namespace detail

std::optional<Hand> handPreset(const std::string& name) {
  if (name == "pr2") return Hand::pr2();
  return std::nullopt;
}

SceneLoadResult loadSceneString(const std::string& yaml, const std::string& displayName) {
  SceneLoadResult result;
  std::optional<Scene> scene;
  detail::readSceneDocument(
      yaml, displayName, "scene", result.diagnostics,
      [&](detail::YamlContext&, detail::MappingReader& reader, std::optional<Scene>& read) {
        scene = std::move(read);
        for (const char* section : {"push", "plan", "task_plan"}) {
          if (reader.tolerated(section)) result.section = section;
        }
      });
  if (!result.diagnostics.hasErrors()) result.scene = std::move(scene);
  return result;
}

SceneLoadResult loadSceneFile(const std::filesystem::path& file) {
  return detail::loadFromFile<SceneLoadResult>(file, loadSceneString);
}

Scene loadSceneFileOrThrow(const std::filesystem::path& file) {
  auto result = loadSceneFile(file);
  if (!result.scene) throw InputError(std::move(result.diagnostics));
  return std::move(*result.scene);
}

}  // namespace clutterplan
