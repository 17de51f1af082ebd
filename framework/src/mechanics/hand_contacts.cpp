#include "clutterplan/mechanics/hand_contacts.hpp"

#include <fmt/format.h>

#include <limits>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

HandContactFinder::HandContactFinder(const std::vector<HandPart>& parts, const Shape& object)
    : object_(object) {
  if (parts.empty() || parts.size() > static_cast<std::size_t>(kMaxHandParts)) {
    throw InvalidArgument(fmt::format("a hand needs 1 to {} parts for contact search, got {}",
                                      kMaxHandParts, parts.size()));
  }
  parts_.reserve(parts.size());
  for (const HandPart& part : parts) parts_.emplace_back(part.placed.shape, part.placed.X_PS);
}

HandContactSet HandContactFinder::find(const Pose2& X_HO, double maxGap) {
  object_.place(X_HO);
  HandContactSet set;
  set.minSeparation = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const OutlineContacts found = collideOutlines(parts_[p], object_, maxGap);
    set.minSeparation = std::min(set.minSeparation, found.separation);
    for (int i = 0; i < found.count; ++i) {
      const OutlineContact& c = found.points[static_cast<std::size_t>(i)];
      set.contacts[static_cast<std::size_t>(set.count++)] = {c.point, c.normal, c.gap,
                                                             static_cast<int>(p)};
    }
  }
  return set;
}

std::vector<HandContact> findHandContacts(const std::vector<HandPart>& parts, const Shape& object,
                                          const Pose2& X_HO, double maxGap) {
  HandContactFinder finder(parts, object);
  const HandContactSet set = finder.find(X_HO, maxGap);
  return {set.contacts.begin(), set.contacts.begin() + set.count};
}

}  // namespace clutterplan
