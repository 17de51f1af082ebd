#include "clutterplan/mechanics/contact_solver.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

const char* toString(ContactMode mode) {
  switch (mode) {
    case ContactMode::kSeparate:
      return "separate";
    case ContactMode::kStick:
      return "stick";
    case ContactMode::kSlidePositive:
      return "slide+";
    case ContactMode::kSlideNegative:
      return "slide-";
  }
  return "unknown";
}

namespace {

// A mode is accepted when every inequality holds to this fraction of the problem's scale.
constexpr double kAcceptTolerance = 1e-9;
// A determinant below this fraction of Hadamard's bound means the mode is singular.
constexpr double kSingularTolerance = 1e-10;
// Twist (3) plus at most three force multipliers: modes with more constraints are singular.
constexpr int kMaxConstraints = 3;

using Vec3 = Eigen::Vector3d;

// A 3×3 system with the given columns, by Cramer's rule; false if the columns are (nearly)
// dependent relative to their lengths (Hadamard's bound), i.e. the mode is singular.
bool solveColumns(const Vec3& u0, const Vec3& u1, const Vec3& u2, const Vec3& w, Vec3& x) {
  const Vec3 c12 = u1.cross(u2);
  const double det = u0.dot(c12);
  const double bound = u0.squaredNorm() * u1.squaredNorm() * u2.squaredNorm();
  if (!(det * det > kSingularTolerance * kSingularTolerance * bound)) return false;
  const double inverse = 1.0 / det;
  x = {w.dot(c12) * inverse, u0.dot(w.cross(u2)) * inverse, u0.dot(u1.cross(w)) * inverse};
  return true;
}

// The problem in scaled units: lengths divided by L so every matrix entry is of order one, which
// keeps small c well conditioned (the rotation row carries c², never 1/c²).
class ModeSearch {
 public:
  ModeSearch(double c, std::span<const ContactInput> contacts)
      : k_(static_cast<int>(contacts.size())) {
    // Any length of the problem's size will do: the largest coordinate, or c.
    double length = c;
    for (const auto& contact : contacts)
      length = std::max(length, contact.point.cwiseAbs().maxCoeff());
    length_ = length > 0.0 ? length : 1.0;
    const double inverseLength = 1.0 / length_;
    const double cs = c * inverseLength;
    c2_ = cs * cs;
    for (int i = 0; i < k_; ++i) {
      const ContactInput& in = contacts[static_cast<std::size_t>(i)];
      const Vec2 r = in.point * inverseLength;
      const Vec2 n = in.normal;
      const Vec2 t = perp(n);
      an_[i] = {n.x(), n.y(), cross(r, n)};
      at_[i] = {t.x(), t.y(), cross(r, t)};
      bn_[i] = in.pusherVelocity.dot(n);
      bt_[i] = in.pusherVelocity.dot(t);
      mu_[i] = in.friction;
      velocityScale_ = std::max(velocityScale_, in.pusherVelocity.cwiseAbs().maxCoeff());
      // Try first what the pusher's velocity suggests: a receding pusher probably separates; an
      // advancing one sticks or slides the way it drags the contact.
      const ContactMode slideFirst =
          bt_[i] >= 0.0 ? ContactMode::kSlidePositive : ContactMode::kSlideNegative;
      const ContactMode slideSecond =
          bt_[i] >= 0.0 ? ContactMode::kSlideNegative : ContactMode::kSlidePositive;
      if (bn_[i] > 0.0) {
        order_[i] = {ContactMode::kStick, slideFirst, slideSecond, ContactMode::kSeparate};
      } else {
        order_[i] = {ContactMode::kSeparate, ContactMode::kStick, slideFirst, slideSecond};
      }
    }
    out_.count = k_;
  }

  // Depth-first over contacts, first contact outermost; stops at the first accepted mode.
  // With keepBest, every mode is evaluated and the least-violating one is kept instead.
  bool search(int i, int budget) {
    if (i == k_) return tryMode();
    for (ContactMode mode : order_[i]) {
      const int cost = mode == ContactMode::kSeparate ? 0 : mode == ContactMode::kStick ? 2 : 1;
      if (cost > budget) continue;
      modes_[i] = mode;
      if (search(i + 1, budget - cost)) return true;
    }
    return false;
  }

  void keepBest() { keepBest_ = true; }
  bool hasCandidate() const { return bestViolation_ < std::numeric_limits<double>::infinity(); }
  const ContactSolution& solution() const { return out_; }
  ContactSolution& solution() { return out_; }

 private:
  bool tryMode() {
    // Kinematic rows C·V = d and force columns D (the wrench is D·λ), at most three of each.
    std::array<Vec3, kMaxConstraints> rows;
    std::array<Vec3, kMaxConstraints> columns;
    std::array<double, kMaxConstraints> rhs{};
    int p = 0;
    auto add = [&](const Vec3& column, const Vec3& row, double value) {
      columns[p] = column;
      rows[p] = row;
      rhs[p] = value;
      ++p;
    };
    for (int i = 0; i < k_; ++i) {
      switch (modes_[i]) {
        case ContactMode::kSeparate:
          break;
        case ContactMode::kStick:
          add(an_[i], an_[i], bn_[i]);
          add(at_[i], at_[i], bt_[i]);
          break;
        case ContactMode::kSlidePositive:
          add(an_[i] + mu_[i] * at_[i], an_[i], bn_[i]);
          break;
        case ContactMode::kSlideNegative:
          add(an_[i] - mu_[i] * at_[i], an_[i], bn_[i]);
          break;
      }
    }
    // Solve M·V = D·λ, C·V = d with M = diag(1, 1, c²): V = V0 + N·z over the null space N of C,
    // then [M·N, −D]·(z, λ) = −M·V0. Each case is one or two 3×3 solves; M is never inverted.
    const Vec3 m(1.0, 1.0, c2_);
    Vec3 twist = Vec3::Zero();
    std::array<double, kMaxConstraints> lambda{};
    Vec3 x;
    if (p == 3) {
      // The kinematic rows fix the twist: V = Σ d_j (c_{j+1} × c_{j+2}) / det C.
      const Vec3 c12 = rows[1].cross(rows[2]);
      const double det = rows[0].dot(c12);
      if (!(det * det > kSingularTolerance * kSingularTolerance * rows[0].squaredNorm() *
                            rows[1].squaredNorm() * rows[2].squaredNorm())) {
        return false;
      }
      twist =
          (rhs[0] * c12 + rhs[1] * rows[2].cross(rows[0]) + rhs[2] * rows[0].cross(rows[1])) / det;
      if (!solveColumns(columns[0], columns[1], columns[2], m.cwiseProduct(twist), x)) return false;
      lambda = {x[0], x[1], x[2]};
    } else if (p == 2) {
      const Vec3 nullDir = rows[0].cross(rows[1]);
      const double nn = nullDir.squaredNorm();
      if (!(nn > kSingularTolerance * kSingularTolerance * rows[0].squaredNorm() *
                     rows[1].squaredNorm())) {
        return false;
      }
      const Vec3 v0 = (rhs[0] * rows[1].cross(nullDir) + rhs[1] * nullDir.cross(rows[0])) / nn;
      if (!solveColumns(m.cwiseProduct(nullDir), -columns[0], -columns[1], -m.cwiseProduct(v0),
                        x)) {
        return false;
      }
      twist = v0 + x[0] * nullDir;
      lambda = {x[1], x[2], 0.0};
    } else if (p == 1) {
      const Vec3& c0 = rows[0];
      const double cc = c0.squaredNorm();
      // A basis of the plane orthogonal to c0, from the axis least aligned with it.
      const Vec3 seed =
          std::abs(c0.x()) <= std::abs(c0.y()) && std::abs(c0.x()) <= std::abs(c0.z())
              ? Vec3::UnitX()
              : (std::abs(c0.y()) <= std::abs(c0.z()) ? Vec3::UnitY() : Vec3::UnitZ());
      const Vec3 n1 = c0.cross(seed);  // any basis will do; no need to normalise
      const Vec3 n2 = c0.cross(n1);
      const Vec3 v0 = (rhs[0] / cc) * c0;
      if (!solveColumns(m.cwiseProduct(n1), m.cwiseProduct(n2), -columns[0], -m.cwiseProduct(v0),
                        x)) {
        return false;
      }
      twist = v0 + x[0] * n1 + x[1] * n2;
      lambda = {x[2], 0.0, 0.0};
    }
    // p == 0: no force, no motion (at c = 0 the turn is undetermined and taken as zero).
    // Forces, in the order the columns were added.
    std::array<double, kMaxSolverContacts> fn{};
    std::array<double, kMaxSolverContacts> ft{};
    double forceScale = 0.0;
    int j = 0;
    for (int i = 0; i < k_; ++i) {
      switch (modes_[i]) {
        case ContactMode::kSeparate:
          break;
        case ContactMode::kStick:
          fn[i] = lambda[j++];
          ft[i] = lambda[j++];
          break;
        case ContactMode::kSlidePositive:
          fn[i] = lambda[j++];
          ft[i] = mu_[i] * fn[i];
          break;
        case ContactMode::kSlideNegative:
          fn[i] = lambda[j++];
          ft[i] = -mu_[i] * fn[i];
          break;
      }
      forceScale = std::max({forceScale, std::abs(fn[i]), std::abs(ft[i])});
    }
    const double scale = velocityScale_ + forceScale + std::numeric_limits<double>::min();
    const double limit =
        keepBest_ ? std::numeric_limits<double>::infinity() : kAcceptTolerance * scale;
    double violation = 0.0;
    for (int i = 0; i < k_; ++i) {
      double v = 0.0;
      switch (modes_[i]) {
        case ContactMode::kSeparate:
          v = bn_[i] - an_[i].dot(twist);  // −u·n
          break;
        case ContactMode::kStick:
          v = std::max(-fn[i], std::abs(ft[i]) - mu_[i] * fn[i]);
          break;
        case ContactMode::kSlidePositive:  // force on n + μt: the object slides along −t
          v = std::max(-fn[i], at_[i].dot(twist) - bt_[i]);
          break;
        case ContactMode::kSlideNegative:
          v = std::max(-fn[i], bt_[i] - at_[i].dot(twist));
          break;
      }
      if (v > limit) return false;
      violation = std::max(violation, v);
    }
    violation /= scale;
    if (keepBest_) {
      if (!(violation < bestViolation_)) return false;
      bestViolation_ = violation;
      store(twist, fn, ft);
      out_.violation = violation;
      return false;  // keep looking
    }
    store(twist, fn, ft);
    return true;
  }

  void store(const Vec3& twist, const std::array<double, kMaxSolverContacts>& fn,
             const std::array<double, kMaxSolverContacts>& ft) {
    out_.twist = {twist.x(), twist.y(), twist.z() / length_};
    for (int i = 0; i < k_; ++i) {
      out_.normalForce[i] = fn[i];
      out_.tangentialForce[i] = ft[i];
      out_.mode[i] = modes_[i];
    }
  }

  int k_;
  double length_ = 1.0;
  double c2_ = 0.0;
  double velocityScale_ = 0.0;
  std::array<Vec3, kMaxSolverContacts> an_, at_;
  std::array<double, kMaxSolverContacts> bn_{}, bt_{}, mu_{};
  std::array<std::array<ContactMode, 4>, kMaxSolverContacts> order_{};
  std::array<ContactMode, kMaxSolverContacts> modes_{};
  bool keepBest_ = false;
  double bestViolation_ = std::numeric_limits<double>::infinity();
  ContactSolution out_;
};

void validate(double c, std::span<const ContactInput> contacts) {
  if (!(std::isfinite(c) && c >= 0.0)) {
    throw InvalidArgument(fmt::format("solveContacts: c must be finite and >= 0, got {}", c));
  }
  if (contacts.size() > static_cast<std::size_t>(kMaxSolverContacts)) {
    throw InvalidArgument(fmt::format("solveContacts: at most {} contacts, got {}",
                                      kMaxSolverContacts, contacts.size()));
  }
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    const ContactInput& in = contacts[i];
    if (!(in.point.allFinite() && in.normal.allFinite() && in.pusherVelocity.allFinite())) {
      throw InvalidArgument(fmt::format("solveContacts: contact {} has non-finite input", i));
    }
    if (std::abs(in.normal.squaredNorm() - 1.0) > 1e-6) {
      throw InvalidArgument(fmt::format("solveContacts: contact {} normal ({}, {}) is not unit", i,
                                        in.normal.x(), in.normal.y()));
    }
    if (!(std::isfinite(in.friction) && in.friction >= 0.0)) {
      throw InvalidArgument(
          fmt::format("solveContacts: contact {} friction must be >= 0, got {}", i, in.friction));
    }
  }
}

}  // namespace

ContactSolution solveContacts(double c, std::span<const ContactInput> contacts) {
  validate(c, contacts);
  ModeSearch search(c, contacts);
  if (search.search(0, kMaxConstraints)) return search.solution();
  // No mode satisfies everything (not seen in practice): return the least-violating one.
  search.keepBest();
  search.search(0, kMaxConstraints);
  CLUTTERPLAN_INVARIANT(search.hasCandidate(), "the all-separate mode always yields a candidate");
  ContactSolution out = search.solution();
  out.status = SolveStatus::kApproximate;
  return out;
}

}  // namespace clutterplan
