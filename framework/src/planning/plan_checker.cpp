#include "clutterplan/planning/plan_checker.hpp"

namespace clutterplan {

PlanChecker::~PlanChecker() = default;
std::vector<ParameterDecl> PlanChecker::parameters() const { return {}; }

}  // namespace clutterplan
