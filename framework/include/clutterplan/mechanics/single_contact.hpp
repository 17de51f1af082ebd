#pragma once
// Closed forms for one point contact (Mason 1986; Lynch & Mason 1996), kept as references that the
// general solver is tested against. r, n, vp are in the object frame; n is the unit inward normal.
#include <utility>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/contact_solver.hpp"

namespace clutterplan {

/// Twist when the contact point moves with the pusher (v(r) = vp). Valid for every c ≥ 0 with
/// c² + |r|² > 0; at c = 0 it is the mass-at-centre limit v = (r·vp) r/|r|², ω = r×vp/|r|².
CLUTTERPLAN_API Twist stickingTwist(double c, const Vec2& r, const Vec2& vp);

/// The motion cone of a contact: twists and contact-point velocities produced by the two
/// friction-cone edges, left = n + μt and right = n − μt (t = perp(n)). Requires c > 0.
struct MotionCone {
  /// V_L = (f_L, r×f_L/c²): the twist produced by the left edge's force f_L = n + μt.
  Twist twistLeft, twistRight;  ///< V_R = (f_R, r×f_R/c²), for the right edge f_R = n − μt
  /// The contact point's velocity under V_L.
  Vec2 velocityLeft, velocityRight;  ///< v_L = v_{V_L}(r), v_R = v_{V_R}(r)
};
/// The motion cone of contact point r with inward normal n and friction mu. Throws
/// InvalidArgument unless c > 0.
CLUTTERPLAN_API MotionCone motionCone(double c, const Vec2& r, const Vec2& n, double mu);

/// Coefficients (α, β) with vp = α·v_L + β·v_R; the contact sticks iff both are ≥ 0.
CLUTTERPLAN_API std::pair<double, double> motionConeCoordinates(const MotionCone& cone,
                                                                const Vec2& vp);

/// Twist when the contact slides with its force along `edgeForce` (n ± μt): V = κ·V_b with
/// V_b = (f_b, r×f_b/c²) and κ = (vp·n)/(v_b·n). Finite at c = 0 (pure rotation about the COM).
CLUTTERPLAN_API Twist slidingTwist(double c, const Vec2& r, const Vec2& n, const Vec2& vp,
                                   const Vec2& edgeForce);

/// Frictionless push: V = k·(n, (r×n)/c²), k = (vp·n)/(1 + (r×n)²/c²), written without dividing by
/// c so it is finite at c = 0 unless r×n = 0 as well.
CLUTTERPLAN_API Twist frictionlessTwist(double c, const Vec2& r, const Vec2& n, const Vec2& vp);

/// Slopes γ = v_t/v_n of the motion-cone edges for a pusher on the face x = px with n = +x at
/// height py: (γ_top, γ_bottom). Requires c > 0.
CLUTTERPLAN_API std::pair<double, double> faceMotionConeSlopes(double c, double px, double py,
                                                               double mu);

/// The answer of singleContactMotion(): the object's twist and what the contact does.
struct SingleContactMotion {
  Twist twist = Twist::Zero();                ///< object twist, object frame; zero when separating
  ContactMode mode = ContactMode::kSeparate;  ///< separate, stick, or slide on one cone edge
};

/// The full single-contact answer by the classical construction: separate if vp·n ≤ 0; stick if vp
/// is inside the motion cone (c > 0) or, at c = 0, if the sticking force lies in the friction cone;
/// otherwise slide on the edge vp lies beyond.
CLUTTERPLAN_API SingleContactMotion singleContactMotion(double c, const Vec2& r, const Vec2& n,
                                                        const Vec2& vp, double mu);

}  // namespace clutterplan
