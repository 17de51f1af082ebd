#include "clutterplan/planning/action_primitive.hpp"

#include <fmt/format.h>

#include "clutterplan/core/error.hpp"

namespace clutterplan {

const char* toString(ActsOn actsOn) {
  switch (actsOn) {
    case ActsOn::kTarget:
      return "target";
    case ActsOn::kOtherObject:
      return "other_object";
  }
  return "?";
}

ActionPrimitive::ActionPrimitive(const PrimitiveInfo& info)
    : name_(info.name != nullptr ? info.name : ""),
      description_(info.description != nullptr ? info.description : ""),
      capabilities_(info.capabilities) {}

ActionPrimitive::~ActionPrimitive() = default;

std::vector<ParameterDecl> ActionPrimitive::parameters() const { return {}; }

void ActionPrimitive::setup(ParameterSet values) {
  const auto declared = parameters();
  const auto& given = values.declarations();
  bool same = declared.size() == given.size();
  for (std::size_t i = 0; same && i < declared.size(); ++i) {
    same = declared[i].name == given[i].name && declared[i].type == given[i].type;
  }
  if (!same) {
    throw InvalidArgument(
        fmt::format("primitive '{}': setup() needs values for the parameters it declares", name_));
  }
  configure(values);
  values_ = std::move(values);
  isSetup_ = true;
}

const ParameterSet& ActionPrimitive::parameterValues() const {
  CLUTTERPLAN_INVARIANT(isSetup_, "primitive '" + name_ + "' was not set up");
  return values_;
}

void ActionPrimitive::configure(const ParameterSet& /*values*/) {}

std::vector<ActionCandidate> ActionPrimitive::candidates(const PlanningContext& context) const {
  return gridCandidates(context.scene());
}

std::vector<ActionCandidate> gridCandidates(const Scene& scene) {
  std::vector<ActionCandidate> out;
  const std::size_t target = scene.targetIndex();
  const auto approaches = scene.planner.approachDeg.values();
  const auto offsets = scene.planner.lateralOffset.values();
  out.reserve(approaches.size() * offsets.size());
  for (double approach : approaches) {
    for (double offset : offsets) {
      out.push_back({static_cast<int>(out.size()), approach, offset, target});
    }
  }
  return out;
}

}  // namespace clutterplan
