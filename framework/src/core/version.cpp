#include "clutterplan/core/version.hpp"

#ifndef CLUTTERPLAN_VERSION_STRING
#error "CLUTTERPLAN_VERSION_STRING must be defined by the build"
#endif

namespace clutterplan {

std::string_view frameworkVersion() { return CLUTTERPLAN_VERSION_STRING; }

}  // namespace clutterplan
