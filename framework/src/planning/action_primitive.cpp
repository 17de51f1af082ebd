#include "clutterplan/planning/action_primitive.hpp"

namespace clutterplan {

ActionPrimitive::~ActionPrimitive() = default;

std::vector<ParameterDecl> ActionPrimitive::parameters() const { return {}; }

std::vector<GraspCandidate> ActionPrimitive::candidates(const PlanningContext& context) const {
  return gridCandidates(context.scene());
}

std::vector<GraspCandidate> gridCandidates(const Scene& scene) {
  std::vector<GraspCandidate> out;
  const auto approaches = scene.planner.approachDeg.values();
  const auto offsets = scene.planner.lateralOffset.values();
  out.reserve(approaches.size() * offsets.size());
  for (double approach : approaches) {
    for (double offset : offsets) {
      out.push_back({static_cast<int>(out.size()), approach, offset});
    }
  }
  return out;
}

}  // namespace clutterplan
