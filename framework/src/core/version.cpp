#include "clutterplan/core/version.hpp"

#include "clutterplan/core/version_config.hpp"

namespace clutterplan {

std::string_view frameworkVersion() { return CLUTTERPLAN_FRAMEWORK_VERSION; }

}  // namespace clutterplan
