#include "bench_check.hpp"

namespace clutterplan::app {

std::optional<BenchCheck> benchCheckFrom(const PluginRegistry& /*registry*/) {
  // Issue 6 fills this in: find the "checker" plugin, replay PlanResult::plan() in the scene and
  // return {target grasped, agrees with the prediction}. Until then --check is refused.
  return std::nullopt;
}

}  // namespace clutterplan::app
