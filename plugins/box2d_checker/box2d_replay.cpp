#include "box2d_replay.hpp"

#include <box2d/box2d.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>

#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"

namespace clutterplan::box2d {
namespace {

b2Vec2 toWorldUnits(const Vec2& p_m) {
  return b2Vec2(static_cast<float>(p_m.x() * kUnitsPerMeter), static_cast<float>(p_m.y() * kUnitsPerMeter));
}
// A unit direction (no scaling).
b2Vec2 toDirection(const Vec2& u) { return b2Vec2(static_cast<float>(u.x()), static_cast<float>(u.y())); }
Vec2 fromWorldUnits(const b2Vec2& p) {
  return Vec2(static_cast<double>(p.x) / kUnitsPerMeter, static_cast<double>(p.y) / kUnitsPerMeter);
}

// What a fixture belongs to, packed into its user data: kind in the high bits, index below.
enum class BodyKind : std::uintptr_t { kObject = 1, kObstacle = 2, kHand = 3 };
struct BodyTag {
  BodyKind kind;
  std::size_t index;  // into scene.objects, scene.obstacles or scene.hand.parts()
};
std::uintptr_t packTag(BodyKind kind, std::size_t index) {
  return (static_cast<std::uintptr_t>(kind) << 32) | static_cast<std::uintptr_t>(index);
}
BodyTag tagOf(b2Fixture* fixture) {
  const std::uintptr_t data = fixture->GetUserData().pointer;
  return {static_cast<BodyKind>(data >> 32), static_cast<std::size_t>(data & 0xffffffffu)};
}

// The shape, placed at X_BS in the body frame, as fixtures of `body`.
void addShapeFixtures(b2Body* body, const Shape& shape, const Pose2& X_BS, b2FixtureDef fixture) {
  if (const Circle* circle = shape.asCircle()) {
    b2CircleShape disc;
    disc.m_p = toWorldUnits(X_BS.translation());
    disc.m_radius = static_cast<float>(circle->radius() * kUnitsPerMeter);
    fixture.shape = &disc;
    body->CreateFixture(&fixture);
    return;
  }
  for (const auto& piece : splitConvexPolygon(shape.vertices())) {
    std::vector<b2Vec2> points;
    points.reserve(piece.size());
    for (const Vec2& v : piece) points.push_back(toWorldUnits(X_BS * v));
    b2PolygonShape polygon;
    polygon.Set(points.data(), static_cast<int32>(points.size()));
    fixture.shape = &polygon;
    body->CreateFixture(&fixture);
  }
}

// Records first touches and sets each contact's friction: the object's own hand–object friction
// against the hand, the scene's hand–object friction for everything else (the paper gives no
// object–object value). Box2D would otherwise mix sqrt(f1·f2) of the two fixtures.
//
// A touch counts once the solver pushed the bodies apart (a normal impulse above
// kContactImpulse), not when their 0.1 mm skins first overlap: bodies that pass within 0.2 mm of
// each other without pressing do not touch, as the planner's 0.1 mm overlap tolerance has it.
class ContactRecorder final : public b2ContactListener {
 public:
  // [mass units · cm/s]; a real push contact delivers ~10⁴ times more per step.
  static constexpr float kContactImpulse = 1e-3f;

  ContactRecorder(const Scene& scene, ReplayResult& result) : scene_(scene), result_(result) {}

  void setTravel(double travel) { travel_ = travel; }
  void setClosing(bool closing) { closing_ = closing; }

  void PostSolve(b2Contact* contact, const b2ContactImpulse* impulse) override {
    float pressed = 0.0f;
    for (int32 i = 0; i < impulse->count; ++i) pressed = std::max(pressed, impulse->normalImpulses[i]);
    if (pressed <= kContactImpulse) return;
    BodyTag a = tagOf(contact->GetFixtureA());
    BodyTag b = tagOf(contact->GetFixtureB());
    if (a.kind == BodyKind::kHand || b.kind == BodyKind::kHand) {
      const BodyTag& other = a.kind == BodyKind::kHand ? b : a;
      if (other.kind != BodyKind::kObject) return;
      const std::string& name = scene_.objects[other.index].name;
      auto& touched = result_.handTouched;
      if (std::find(touched.begin(), touched.end(), name) == touched.end()) touched.push_back(name);
      return;
    }
    // An object first; two objects in scene order.
    if (a.kind != BodyKind::kObject || (b.kind == BodyKind::kObject && b.index < a.index)) std::swap(a, b);
    const std::string& first = scene_.objects[a.index].name;
    const std::string& second =
        b.kind == BodyKind::kObject ? scene_.objects[b.index].name : scene_.obstacles[b.index].name;
    if (pairs_.insert({first, second}).second) result_.contacts.push_back({first, second, travel_, closing_});
  }

  void PreSolve(b2Contact* contact, const b2Manifold* /*oldManifold*/) override {
    const BodyTag a = tagOf(contact->GetFixtureA());
    const BodyTag b = tagOf(contact->GetFixtureB());
    double mu = scene_.physics.handObjectFriction;
    if (a.kind == BodyKind::kHand && b.kind == BodyKind::kObject) mu = scene_.frictionFor(scene_.objects[b.index]);
    if (b.kind == BodyKind::kHand && a.kind == BodyKind::kObject) mu = scene_.frictionFor(scene_.objects[a.index]);
    contact->SetFriction(static_cast<float>(mu));
  }

 private:
  const Scene& scene_;
  ReplayResult& result_;
  double travel_ = 0.0;
  bool closing_ = false;
  std::set<std::pair<std::string, std::string>> pairs_;
};

// Support friction matching the ellipsoid limit surface: one friction joint at the COM whose
// force and torque limits follow the previous step's twist V, so that the resisting wrench is the
// ellipsoid's normal at V: f = F·v/s, m = F·c²·ω/s with s = sqrt(|v|² + c²ω²). Fixed limits would
// be a cylinder (|f| ≤ F and |m| ≤ F·c independently), under which off-centre pushes barely turn.
struct SupportedObject {
  b2Body* body = nullptr;
  b2FrictionJoint* joint = nullptr;
  double maxForce = 0.0;  // F = μ_s·m·g
  double c = 0.0;         // limit-surface radius [world units]
  Pose2 X_WO_initial;     // the scene's pose, exact
  b2Vec2 startPosition;   // the same, as Box2D holds it (float)
  float startAngle = 0.0f;

  // The pose as the scene's exact initial pose plus Box2D's displacement, so that an object that
  // never moves reads back exactly as written rather than rounded to float.
  Pose2 pose() const {
    const b2Vec2 moved = body->GetPosition() - startPosition;
    const double turned = static_cast<double>(body->GetAngle() - startAngle);
    return Pose2(X_WO_initial.translation() + fromWorldUnits(moved), wrapAngle(X_WO_initial.yaw() + turned));
  }

  void updateFrictionLimits(bool ellipsoid) const {
    const b2Vec2 v = body->GetLinearVelocity();
    const double speed = std::hypot(static_cast<double>(v.x), static_cast<double>(v.y));
    const double turn = std::abs(static_cast<double>(body->GetAngularVelocity()));
    const double s = std::sqrt(speed * speed + c * c * turn * turn);
    if (!ellipsoid || s < 1e-9) {  // at rest: the whole surface is available
      joint->SetMaxForce(static_cast<float>(maxForce));
      joint->SetMaxTorque(static_cast<float>(maxForce * c));
      return;
    }
    joint->SetMaxForce(static_cast<float>(maxForce * speed / s));
    joint->SetMaxTorque(static_cast<float>(maxForce * c * c * turn / s));
  }
};

// A body of `type` at X_WB, awake for the whole replay.
b2Body* createBody(b2World& world, b2BodyType type, const Pose2& X_WB) {
  b2BodyDef def;
  def.type = type;
  def.position = toWorldUnits(X_WB.translation());
  def.angle = static_cast<float>(X_WB.yaw());
  def.allowSleep = false;
  return world.CreateBody(&def);
}

// Fixture settings shared by every body: restitution 0, the scene's friction (contacts override
// it in PreSolve), and the tag that names the body in contact callbacks.
b2FixtureDef fixtureFor(const Scene& scene, BodyKind kind, std::size_t index) {
  b2FixtureDef fixture;
  fixture.friction = static_cast<float>(scene.physics.handObjectFriction);
  fixture.restitution = 0.0f;
  fixture.userData.pointer = packTag(kind, index);
  return fixture;
}

class Replay {
 public:
  Replay(const Scene& scene, const ReplayRequest& request, const Box2dSettings& settings)
      : scene_(scene), request_(request), settings_(settings), world_(b2Vec2(0.0f, 0.0f)),
        recorder_(scene, result_), dt_(1.0 / settings.rateHz) {
    world_.SetAllowSleeping(false);
    world_.SetContactListener(&recorder_);
    b2BodyDef groundDef;
    ground_ = world_.CreateBody(&groundDef);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) addObject(i);
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i) addObstacle(i);
    const auto& parts = scene.hand.parts();
    for (std::size_t i = 0; i < parts.size(); ++i) addHandPart(i);
    result_.trajectories_W.resize(scene.objects.size());
  }

  ReplayResult run() {
    push();
    for (auto* part : hand_) part->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    if (request_.closeFingers && scene_.hand.isGripper()) closeFingers();
    return std::move(result_);
  }

 private:
  void addObject(std::size_t index) {
    const SceneObject& object = scene_.objects[index];
    b2Body* body = createBody(world_, b2_dynamicBody, object.X_WO);
    b2FixtureDef fixture = fixtureFor(scene_, BodyKind::kObject, index);
    fixture.density = 1.0f;  // mass ∝ footprint area; only ratios between objects matter
    addShapeFixtures(body, object.replayShape(), Pose2(), fixture);
    // The object frame's origin is the COM (the scene model's convention), whatever the
    // footprint's area centroid; the inertia stays Box2D's, about that origin.
    b2MassData mass;
    body->GetMassData(&mass);
    mass.center.SetZero();
    body->SetMassData(&mass);

    SupportedObject supported;
    supported.body = body;
    supported.X_WO_initial = object.X_WO;
    supported.startPosition = body->GetPosition();
    supported.startAngle = body->GetAngle();
    supported.maxForce = scene_.support.friction * static_cast<double>(body->GetMass()) * kGravity;
    supported.c =
        limitSurfaceRadius(object.replayShape(), request_.pressureOf(index)) * kUnitsPerMeter;
    b2FrictionJointDef joint;
    joint.bodyA = ground_;
    joint.bodyB = body;
    joint.localAnchorA = body->GetPosition();
    joint.localAnchorB.SetZero();
    joint.collideConnected = false;
    supported.joint = static_cast<b2FrictionJoint*>(world_.CreateJoint(&joint));
    supported.updateFrictionLimits(settings_.ellipsoidSupport);
    objects_.push_back(supported);
  }

  void addObstacle(std::size_t index) {
    const Obstacle& obstacle = scene_.obstacles[index];
    b2Body* body = createBody(world_, b2_staticBody, obstacle.X_WO);
    addShapeFixtures(body, obstacle.replayShape(), Pose2(),
                     fixtureFor(scene_, BodyKind::kObstacle, index));
  }

  // Each hand part is its own kinematic body with its origin at the hand frame's, so the fingers
  // can close while the palm stays; during the push all parts share one velocity.
  void addHandPart(std::size_t index) {
    const HandPart& part = scene_.hand.parts()[index];
    b2Body* body = createBody(world_, b2_kinematicBody, request_.X_WH0);
    addShapeFixtures(body, part.placed.shape, part.placed.X_PS, fixtureFor(scene_, BodyKind::kHand, index));
    hand_.push_back(body);
    if (part.name == "left_finger") leftFinger_ = body;
    if (part.name == "right_finger") rightFinger_ = body;
  }

  void step() {
    for (const auto& object : objects_) object.updateFrictionLimits(settings_.ellipsoidSupport);
    world_.Step(static_cast<float>(dt_), settings_.velocityIterations, settings_.positionIterations);
    ++result_.steps;
  }

  void recordSample(double travel) {
    for (std::size_t i = 0; i < objects_.size(); ++i) {
      result_.trajectories_W[i].push_back({travel, objects_[i].pose()});
    }
  }

  std::optional<std::size_t> targetIndex() const {
    for (std::size_t i = 0; i < scene_.objects.size(); ++i) {
      if (scene_.objects[i].target) return i;
    }
    return std::nullopt;
  }

  // The target's COM in the grasp region of the hand at `travel`, with the fingertip line moved
  // `beyond` forward.
  bool targetGraspable(double travel, double beyond = 0.0) const {
    auto region = graspRegionOf(scene_.hand);
    if (region) region->fingertipX += beyond;
    const auto target = targetIndex();
    if (!region || !target) return false;
    const Pose2 X_WH(request_.X_WH0.translation() + travel * request_.X_WH0.xAxis(), request_.X_WH0.yaw());
    const Vec2 com_H = X_WH.inverse() * objects_[*target].pose().translation();
    return region->contains(com_H);
  }

  // The hand moves by velocity (never teleported) in equal steps no faster than handSpeed, with a
  // whole number of steps per trajectory sample.
  void push() {
    const double distance = request_.distance * kUnitsPerMeter;
    const double nominal = settings_.handSpeed * kUnitsPerMeter * dt_;
    const double spacing = request_.sampleSpacing * kUnitsPerMeter;
    const long stepsPerSample = std::max(1L, static_cast<long>(std::ceil(spacing / nominal - 1e-9)));
    const double perStep = spacing / static_cast<double>(stepsPerSample);
    const long steps = static_cast<long>(std::ceil(distance / perStep - 1e-9));
    const b2Vec2 direction = toDirection(request_.X_WH0.xAxis());
    recordSample(0.0);
    if (targetGraspable(0.0)) {
      result_.targetGraspableAt = 0.0;
      if (request_.stopWhenGraspable) return;
    }
    double travel = 0.0;
    for (long k = 1; k <= steps; ++k) {
      const double next = std::min(static_cast<double>(k) * perStep, distance);
      const float speed = static_cast<float>((next - travel) / dt_);
      for (auto* part : hand_) part->SetLinearVelocity(speed * direction);
      recorder_.setTravel(next / kUnitsPerMeter);
      step();
      travel = next;
      const double travel_m = travel / kUnitsPerMeter;
      const bool graspableNow = !result_.targetGraspableAt && targetGraspable(travel_m);
      if (graspableNow) result_.targetGraspableAt = travel_m;
      const bool last = k == steps || (graspableNow && request_.stopWhenGraspable);
      if (k % stepsPerSample == 0 || last) recordSample(travel_m);
      if (last) break;
    }
    result_.travel = travel / kUnitsPerMeter;
  }

  // Whether the finger touches something in front of it (on the side it closes towards), and
  // whether that something is the target.
  struct FingerContact {
    bool blocked = false;
    bool onTarget = false;
  };
  FingerContact fingerContact(b2Body* finger, const b2Vec2& closing) const {
    FingerContact out;
    const auto target = targetIndex();
    for (b2ContactEdge* edge = finger->GetContactList(); edge != nullptr; edge = edge->next) {
      b2Contact* contact = edge->contact;
      if (!contact->IsTouching()) continue;
      b2WorldManifold manifold;
      contact->GetWorldManifold(&manifold);
      const bool fingerIsA = contact->GetFixtureA()->GetBody() == finger;
      const b2Vec2 outward = fingerIsA ? manifold.normal : -manifold.normal;  // finger → other
      if (b2Dot(outward, closing) < 0.3f) continue;
      out.blocked = true;
      const BodyTag other = tagOf(fingerIsA ? contact->GetFixtureB() : contact->GetFixtureA());
      if (other.kind == BodyKind::kObject && target && other.index == *target) out.onTarget = true;
    }
    return out;
  }

  // The fingers close like a position-controlled gripper that stops on contact: each finger moves
  // at closingSpeed whenever nothing is in front of it, so a finger whose object was pushed away
  // by the other closes again. Closing ends when both fingers have been at rest (blocked or at the
  // hand's midline) for kRestSteps steps; then the world settles. Grasped: both rest on the target
// and its COM lies between them.
  void closeFingers() {
    constexpr int kRestSteps = 10;
    recorder_.setClosing(true);
    const GripperGeometry& gripper = *scene_.hand.gripper();
    const double limit = 0.5 * gripper.opening * kUnitsPerMeter;
    const double perStep = settings_.closingSpeed * kUnitsPerMeter * dt_;
    struct Finger {
      b2Body* body;
      b2Vec2 direction;
      double closed = 0.0;
    };
    Finger fingers[2] = {{leftFinger_, toDirection(-request_.X_WH0.yAxis())},
                         {rightFinger_, toDirection(request_.X_WH0.yAxis())}};
    // Generous: every finger may stop and restart a few times on the way to the midline.
    const long maxSteps = 4 * static_cast<long>(std::ceil(limit / perStep)) + kRestSteps;
    int restingFor = 0;
    for (long k = 0; k < maxSteps && restingFor < kRestSteps; ++k) {
      bool resting = true;
      for (auto& finger : fingers) {
        const bool blocked = fingerContact(finger.body, finger.direction).blocked;
        const double move = blocked ? 0.0 : std::min(perStep, limit - finger.closed);
        if (move > 1e-12) resting = false;
        finger.body->SetLinearVelocity(static_cast<float>(move / dt_) * finger.direction);
        finger.closed += move;
      }
      restingFor = resting ? restingFor + 1 : 0;
      step();
    }
    for (auto& finger : fingers) finger.body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    const long settleSteps = static_cast<long>(std::ceil(settings_.settleTime / dt_));
    for (long k = 0; k < settleSteps; ++k) step();
    // Between the fingers: both rest on the target, and its COM is between them, at most
    // kGraspedComBeyondFingertips past the fingertip line. The planner stops the push as soon as
    // the COM crosses that line, so closing may leave it a little beyond; a corner pinched at the
    // fingertips leaves it half an object (≥ 2.5 cm for the household set) beyond.
    result_.targetGrasped = fingerContact(fingers[0].body, fingers[0].direction).onTarget &&
                            fingerContact(fingers[1].body, fingers[1].direction).onTarget &&
                            targetGraspable(result_.travel, kGraspedComBeyondFingertips);
    for (const auto& object : objects_) result_.closed_W.push_back(object.pose());
  }

  const Scene& scene_;
  const ReplayRequest& request_;
  const Box2dSettings& settings_;
  ReplayResult result_;
  b2World world_;
  ContactRecorder recorder_;
  double dt_;
  b2Body* ground_ = nullptr;
  std::vector<SupportedObject> objects_;  // scene order
  std::vector<b2Body*> hand_;             // hand parts, in Hand::parts() order
  b2Body* leftFinger_ = nullptr;
  b2Body* rightFinger_ = nullptr;
};

void validate(const ReplayRequest& request, const Box2dSettings& settings) {
  auto positive = [](double value) { return std::isfinite(value) && value > 0.0; };
  // Zero is a grasp whose target starts between the fingers: the fingers just close.
  if (!std::isfinite(request.distance) || request.distance < 0.0) {
    throw InvalidArgument(fmt::format("push distance must be finite and non-negative, not {}", request.distance));
  }
  if (!positive(request.sampleSpacing)) throw InvalidArgument("sample spacing must be positive");
  if (!request.X_WH0.isFinite()) throw InvalidArgument("the hand's start pose is not finite");
  if (!positive(settings.rateHz) || !positive(settings.handSpeed) || !positive(settings.closingSpeed) ||
      settings.velocityIterations < 1 || settings.positionIterations < 1 || !(settings.settleTime >= 0.0)) {
    throw InvalidArgument("Box2D settings out of range");
  }
}

}  // namespace

std::vector<std::vector<Vec2>> splitConvexPolygon(const std::vector<Vec2>& vertices, int maxVertices) {
  if (maxVertices < 3) throw InvalidArgument("pieces need at least 3 vertices");
  const auto n = static_cast<int>(vertices.size());
  if (n <= maxVertices) return {vertices};
  // Fan from vertex 0: each piece is vertex 0 and a run of consecutive vertices, the runs sharing
  // their end vertices. Subsets of a convex polygon's vertices in order are convex.
  std::vector<std::vector<Vec2>> pieces;
  for (int first = 1; first < n - 1; first += maxVertices - 2) {
    std::vector<Vec2> piece{vertices[0]};
    const int last = std::min(n - 1, first + maxVertices - 2);
    for (int i = first; i <= last; ++i) piece.push_back(vertices[static_cast<std::size_t>(i)]);
    pieces.push_back(std::move(piece));
    if (last == n - 1) break;
  }
  return pieces;
}

ReplayResult replayInBox2d(const Scene& scene, const ReplayRequest& request, const Box2dSettings& settings) {
  validate(request, settings);
  if (!request.objectPressures.empty() && request.objectPressures.size() != scene.objects.size()) {
    throw InvalidArgument(fmt::format("{} per-object pressure distributions for {} objects",
                                      request.objectPressures.size(), scene.objects.size()));
  }
  // Box2D 2.4.1 counts GJK and time-of-impact calls in unsynchronised globals (b2_gjkCalls, …):
  // replays on several threads would race on them, so they take turns.
  static std::mutex box2dGlobals;
  const std::lock_guard<std::mutex> lock(box2dGlobals);
  // b2World is large; keep it off the stack.
  auto replay = std::make_unique<Replay>(scene, request, settings);
  return replay->run();
}

}  // namespace clutterplan::box2d
