#pragma once
// Contacts between the rigid parts of a hand and one object, in the hand frame H.
#include <array>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/mechanics/convex_outline.hpp"
#include "clutterplan/scene/hand.hpp"

namespace clutterplan {

/// One contact between a hand part and the object, in the hand frame.
struct HandContact {
  Vec2 point_H = Vec2::Zero();    ///< on the object's boundary
  Vec2 normal_H = Vec2::UnitX();  ///< unit, from the hand part into the object
  double gap = 0.0;               ///< signed separation along normal_H; negative: interpenetration
  int part = 0;                   ///< index into the parts the finder was built from
};

/// Most rigid parts a HandContactFinder accepts.
inline constexpr int kMaxHandParts = 4;
/// Most contacts a HandContactSet holds: two per part.
inline constexpr int kMaxHandContacts = 2 * kMaxHandParts;

/// Up to two contacts per part, ordered by part then along the face.
struct HandContactSet {
  int count = 0;                                         ///< contacts found
  std::array<HandContact, kMaxHandContacts> contacts{};  ///< the first `count` are set
  /// Smallest lower bound on the part–object distance over all parts (negative: overlap depth).
  double minSeparation = 0.0;
};

/// Finds hand–object contacts for many object poses; builds the outlines once so that each query
/// is allocation-free.
class CLUTTERPLAN_API HandContactFinder {
 public:
  /// Throws InvalidArgument for more than kMaxHandParts parts or none.
  HandContactFinder(const std::vector<HandPart>& parts, const Shape& object);

  /// Contacts whose gap is ≤ maxGap with the object at X_HO (its pose in the hand frame).
  HandContactSet find(const Pose2& X_HO, double maxGap);

  /// Number of hand parts the finder was built from.
  int partCount() const { return static_cast<int>(parts_.size()); }

 private:
  std::vector<ConvexOutline> parts_;
  ConvexOutline object_;
};

/// One-shot convenience wrapper around HandContactFinder.
CLUTTERPLAN_API std::vector<HandContact> findHandContacts(const std::vector<HandPart>& parts,
                                                          const Shape& object, const Pose2& X_HO,
                                                          double maxGap);

}  // namespace clutterplan
