#pragma once
// Exact quasi-static solver for an object pushed at a few point contacts, on an ellipsoidal limit
// surface with radius c. With V = A·W, A = diag(1, 1, 1/c²), W = Σ J_iᵀ f_i and the relative
// contact velocity u_i = J_i·V − vp_i, each contact obeys
//   0 ≤ f_n ⊥ u·n ≥ 0  and Coulomb friction |f_t| ≤ μ f_n, sliding opposite to the force.
// The problem is solved by enumerating contact modes; see docs/physics.md.
#include <array>
#include <cstdint>
#include <span>

#include "clutterplan/core/export.hpp"
#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/mechanics/twist.hpp"

namespace clutterplan {

/// What a contact does. Slide+ means the force lies on the friction-cone edge n + μt (t = perp(n)),
/// so the object's contact point slides along −t relative to the pusher; slide− the mirror image.
enum class ContactMode : std::uint8_t { kSeparate, kStick, kSlidePositive, kSlideNegative };

/// The mode's name: "separate", "stick", "slide+" or "slide-".
CLUTTERPLAN_API const char* toString(ContactMode mode);

/// One pusher contact, all vectors in the object frame.
struct ContactInput {
  Vec2 point = Vec2::Zero();           ///< r: contact point relative to the COM
  Vec2 normal = Vec2::UnitX();         ///< n: unit, from the pusher into the object
  Vec2 pusherVelocity = Vec2::Zero();  ///< vp: velocity of the pusher's material point at the contact
  double friction = 0.6;               ///< μ ≥ 0 between pusher and object
};

/// Most contacts solveContacts() accepts; sizes the fixed arrays of ContactSolution.
inline constexpr int kMaxSolverContacts = 6;

/// Whether solveContacts() found a mode that satisfies every condition.
enum class SolveStatus : std::uint8_t {
  kSolved,       ///< every complementarity condition holds (to a relative 1e-9)
  kApproximate,  ///< no mode satisfied all conditions; the least-violating candidate is returned
};

/// The result of solveContacts(): the object's twist and, per contact, its force and mode.
struct ContactSolution {
  SolveStatus status = SolveStatus::kSolved;  ///< kApproximate when no mode was exact
  Twist twist = Twist::Zero();  ///< object twist, object frame
  int count = 0;  ///< contacts solved: the first `count` entries of the arrays below are set
  std::array<double, kMaxSolverContacts> normalForce{};      ///< f_n ≥ 0, along n
  std::array<double, kMaxSolverContacts> tangentialForce{};  ///< f_t, along t = perp(n)
  std::array<ContactMode, kMaxSolverContacts> mode{};        ///< what each contact does
  /// Largest violated complementarity condition of the returned candidate, relative to the
  /// problem's velocity and force scale; 0 when kSolved.
  double violation = 0.0;

  /// Force of the pusher on the object at contact i (object frame), given that contact's normal.
  Vec2 force(int i, const Vec2& normal) const {
    return normalForce[i] * normal + tangentialForce[i] * perp(normal);
  }
};

/// Solves the quasi-static contact problem exactly by mode enumeration (each contact: separate,
/// stick, slide+ or slide−), depth-first with the first contact outermost, and returns the first
/// mode whose equalities are non-singular and whose inequalities hold. Per contact the modes are
/// tried in an order predicted from the pusher's velocity there (advancing: stick, the slide it
/// drags toward, the other slide, separate; receding: separate first), so the choice is a fixed
/// function of the input: deterministic. Only modes with at most three kinematic constraints (stick
/// counts two, slide one) are tried; any mode with more is singular, because the twist has three
/// components. Where forces are not unique — several contacts on one line, e.g. a face on the palm
/// — the twist still is, and one valid force distribution is returned.
/// Each mode is one or two 3×3 solves in units scaled by the contacts' size, with the rotation row
/// carrying c² (never 1/c²), so c = 0 (mass at the centre) is exact and small c well conditioned.
/// No heap allocation. If no mode is exact (not observed in tests), the least-violating one is
/// returned with SolveStatus::kApproximate.
/// Throws InvalidArgument for more than kMaxSolverContacts contacts, c < 0, μ < 0, a normal that is
/// not unit length, or non-finite input.
CLUTTERPLAN_API ContactSolution solveContacts(double c, std::span<const ContactInput> contacts);

}  // namespace clutterplan
