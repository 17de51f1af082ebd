#include "clutterplan/mechanics/finger_closing.hpp"

#include <fmt/format.h>

#include <boost/container/small_vector.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "clutterplan/core/error.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"

namespace clutterplan {
namespace {

constexpr int kDiscSides = 64;
// The unit 64-gon's vertices, computed once (a closing tests a disc's outline many times).
const std::array<Vec2, kDiscSides>& unitDiscPolygon() {
  static const std::array<Vec2, kDiscSides> vertices = [] {
    std::array<Vec2, kDiscSides> out;
    for (int i = 0; i < kDiscSides; ++i) {
      const double a = 2.0 * kPi * i / kDiscSides;
      out[static_cast<std::size_t>(i)] = Vec2(std::cos(a), std::sin(a));
    }
    return out;
  }();
  return vertices;
}

// Points of an outline, on the stack for a disc's 64-gon or a box (a closing tests the outline
// at every step of the finger's push).
using Points = boost::container::small_vector<Vec2, kDiscSides + 8>;

// A footprint's outline in its own frame, made once per closing: a box's or polygon's vertices,
// or a disc's radius (its outline the unit 64-gon scaled, within 0.1 % of the radius).
struct LocalOutline {
  explicit LocalOutline(const Shape& shape) {
    if (const auto* circle = shape.asCircle()) {
      radius = circle->radius();
    } else {
      const std::vector<Vec2> v = shape.vertices();
      vertices.assign(v.begin(), v.end());
    }
  }
  std::optional<double> radius;  // a disc's
  Points vertices;               // a box's or polygon's
};

// The footprint's outline at X_HO as a polygon, clipped to the strip the fingers sweep as they
// close, 0 ≤ x ≤ fingerLength: only that part can touch them (what lies beyond the fingertips
// they close past).
void touchPoints(const LocalOutline& outline, const Pose2& X_HO, double fingerLength, Points& out) {
  Points polygon;
  if (outline.radius) {
    for (const Vec2& u : unitDiscPolygon()) {
      polygon.push_back(X_HO.translation() + *outline.radius * u);
    }
  } else {
    for (const Vec2& v : outline.vertices) polygon.push_back(X_HO * v);
  }
  // Sutherland–Hodgman against x ≥ 0 and x ≤ fingerLength.
  auto clip = [](const Points& in, double bound, double sign, Points& clipped) {
    clipped.clear();
    const std::size_t n = in.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& a = in[i];
      const Vec2& b = in[i + 1 < n ? i + 1 : 0];
      const double da = sign * (bound - a.x());  // ≥ 0: inside
      const double db = sign * (bound - b.x());
      if (da >= 0.0) clipped.push_back(a);
      if ((da >= 0.0) != (db >= 0.0)) clipped.push_back(a + (b - a) * (da / (da - db)));
    }
  };
  // A side every vertex lies within is left as it is: clipping there gives back each vertex, in
  // order, and no crossing.
  if (std::any_of(polygon.begin(), polygon.end(),
                  [&](const Vec2& v) { return !(v.x() <= fingerLength); })) {
    clip(polygon, fingerLength, 1.0, out);
    if (out.empty()) return;
    polygon.swap(out);
  }
  if (std::any_of(polygon.begin(), polygon.end(), [](const Vec2& v) { return !(v.x() >= 0.0); })) {
    clip(polygon, 0.0, -1.0, out);
  } else {
    out.swap(polygon);
  }
}

struct Extent {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
};

Extent yExtent(const Points& points) {
  Extent e;
  for (const Vec2& p : points) {
    e.low = std::min(e.low, p.y());
    e.high = std::max(e.high, p.y());
  }
  return e;
}

// The extent across the fingers of the whole outline at X_HO (no clipping): a polygon's vertices,
// or a disc's 64-gon.
Extent outlineYExtent(const LocalOutline& outline, const Pose2& X_HO) {
  Extent e;
  auto add = [&e](double y) {
    e.low = std::min(e.low, y);
    e.high = std::max(e.high, y);
  };
  if (outline.radius) {
    for (const Vec2& u : unitDiscPolygon()) add(X_HO.y() + *outline.radius * u.y());
  } else {
    for (const Vec2& v : outline.vertices) add((X_HO * v).y());
  }
  return e;
}

// The x-interval of the points within kFingerContactBand of the face at y = face (where a finger
// pressing on that face touches).
Extent contactSpan(const Points& points, double face) {
  Extent span{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (const Vec2& p : points) {
    if (std::abs(p.y() - face) <= kFingerContactBand) {
      span.low = std::min(span.low, p.x());
      span.high = std::max(span.high, p.x());
    }
  }
  return span;
}

// Which fingers touch the footprint at X_HO only with the corners of their tips: where its
// extreme across the fingers within the strip (`points`, extent `y`) is where the strip cuts it
// and the whole outline reaches farther, so that it widens on beyond the fingertips.
struct TipContacts {
  bool left = false;
  bool right = false;
};
TipContacts tipContacts(const LocalOutline& object, const Pose2& X_HO, const Points& points,
                        const Extent& y, double fingerLength) {
  const double tips = fingerLength - 1e-9;
  const bool leftAtTips = contactSpan(points, y.high).low >= tips;
  const bool rightAtTips = contactSpan(points, y.low).low >= tips;
  if (!leftAtTips && !rightAtTips) return {};  // the whole outline need not be placed
  Points all;
  touchPoints(object, X_HO, std::numeric_limits<double>::infinity(), all);
  const Extent whole = yExtent(all);
  return {leftAtTips && whole.high > y.high + kFingerContactBand,
          rightAtTips && whole.low < y.low - kFingerContactBand};
}

// True if the footprint is symmetric about its frame's origin (its centre of mass): a disc, a
// box, any polygon whose vertices are their own negatives.
bool pointSymmetric(const Shape& shape) {
  if (shape.asCircle() != nullptr) return true;
  const std::vector<Vec2> vertices = shape.vertices();
  return std::all_of(vertices.begin(), vertices.end(), [&](const Vec2& v) {
    return std::any_of(vertices.begin(), vertices.end(),
                       [&](const Vec2& w) { return (v + w).norm() <= 1e-9; });
  });
}

// Whether the object at X_HO, touched by both fingers, is held (see the header).
FingerClosing judge(const GripperGeometry& g, const LocalOutline& object, const Pose2& X_HO) {
  FingerClosing out;
  out.X_HO = X_HO;
  Points points;
  touchPoints(object, X_HO, g.fingerLength, points);
  if (points.empty()) {
    out.why = "no part of it lies along the fingers";
    return out;
  }
  const Extent y = yExtent(points);
  // Fingers that both meet the object only with their tips' corners hold nothing reliably: the
  // squeeze turns it about those corners.
  const TipContacts tips = tipContacts(object, X_HO, points, y, g.fingerLength);
  if (tips.left && tips.right) {
    out.why = "both fingers touch it only with their tips (it widens beyond the fingertips)";
    return out;
  }
  if (!(X_HO.x() < g.fingerLength + kHeldComBeyondFingertips)) {
    out.why = "its centre of mass is beyond the fingertips once they close";
    return out;
  }
  out.held = true;
  return out;
}

}  // namespace

FingerClosing closeFingersOn(const Hand& hand, const Shape& object, double c, double mu,
                             const Pose2& X_HO) {
  const GripperGeometry* g = hand.gripper();
  if (g == nullptr) throw InvalidArgument("closing the fingers needs a gripper");
  const double half = 0.5 * g->opening;
  const LocalOutline outline(object);
  Points along;
  touchPoints(outline, X_HO, g->fingerLength, along);
  if (along.empty()) {
    FingerClosing out;
    out.X_HO = X_HO;
    out.why = "no part of it lies along the fingers";
    return out;
  }
  const Extent y = yExtent(along);
  const double gapLeft = half - y.high;
  const double gapRight = y.low + half;
  if (gapLeft < -kFingerContactBand || gapRight < -kFingerContactBand) {
    FingerClosing out;
    out.X_HO = X_HO;
    out.why =
        fmt::format("it reaches {:.1f} mm into the {} finger", -1e3 * std::min(gapLeft, gapRight),
                    gapLeft < gapRight ? "left" : "right");
    return out;
  }
  // Both fingers close by the smaller gap; where the other's gap is about as small, both touch
  // at once and nothing is pushed.
  const bool leftFirst = gapLeft <= gapRight;
  const double first = std::min(gapLeft, gapRight);
  const double rest = std::max(gapLeft, gapRight) - first;
  if (rest <= kFingerContactBand || object.asCircle() != nullptr) {
    // A disc pushed by a flat finger only translates (the contact normal passes through its
    // centre) and stays as wide: it ends centred between the fingers.
    const double shift = leftFirst ? -0.5 * rest : 0.5 * rest;
    return judge(*g, outline, X_HO.translated(Vec2(0.0, shift)));
  }
  // A finger that first meets it with its tip's corner, where it widens on beyond the
  // fingertips, pushes on an edge that slopes away. A footprint symmetric about its centre of
  // mass turns flat against the finger (the other finger then meets the opposite face); one that
  // is not can be turned about the corner and out of the fingers (the Box2D checker's cheese
  // wedges), so it is not counted as held.
  const TipContacts tips = tipContacts(outline, X_HO, along, y, g->fingerLength);
  if ((leftFirst ? tips.left : tips.right) && !pointSymmetric(object)) {
    FingerClosing out;
    out.X_HO = X_HO;
    out.why = fmt::format(
        "the {} finger first touches it only with its tip, where it widens "
        "beyond the fingertips",
        leftFirst ? "left" : "right");
    return out;
  }
  // Frame F: the first finger's closing direction as +x, at where it touches.
  const std::string name = leftFirst ? "left_finger" : "right_finger";
  const Pose2 X_HF(0.0, leftFirst ? -first : first, leftFirst ? -0.5 * kPi : 0.5 * kPi);
  const Pose2 X_FH = X_HF.inverse();
  std::vector<HandPart> finger;
  for (const HandPart& part : hand.parts()) {
    if (part.name != name) continue;
    HandPart moved = part;
    moved.placed.X_PS = X_FH * part.placed.X_PS;
    finger.push_back(moved);
  }
  PushSimulator simulator(finger, std::nullopt, object, c, mu);
  PushOptions options;
  options.distance = rest + kFingerContactBand;
  options.step = 2.5e-4;
  options.sampleSpacing = 2.5e-4;
  const PushResult pushed = simulator.push(X_FH * X_HO, options);
  // The other finger's face after the first has pushed `t`: it has closed by first + t.
  Points points;
  for (const PushSample& sample : pushed.trajectory) {
    const Pose2 X_HOt = X_HF * sample.X_H0O;
    // The part along the fingers lies within the whole outline's extent across them: where that
    // does not reach the face (by far more than rounding moves a clipped point), neither does it.
    constexpr double kSlack = 1e-9;
    const Extent whole = outlineYExtent(outline, X_HOt);
    if (leftFirst ? whole.low > -half + first + sample.travel + kSlack
                  : whole.high < half - first - sample.travel - kSlack) {
      continue;
    }
    touchPoints(outline, X_HOt, g->fingerLength, points);
    if (points.empty()) continue;
    const Extent e = yExtent(points);
    const bool meets =
        leftFirst ? e.low <= -half + first + sample.travel : e.high >= half - first - sample.travel;
    if (meets) {
      FingerClosing out = judge(*g, outline, X_HOt);
      out.pushed = sample.travel;
      return out;
    }
  }
  FingerClosing out;
  out.X_HO = X_HF * pushed.finalPose();
  out.pushed = pushed.finalTravel();
  out.why = "the first finger to touch it pushes it out of the fingers' reach";
  return out;
}

}  // namespace clutterplan
