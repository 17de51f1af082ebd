#pragma once
#include <string_view>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// The framework's version, "MAJOR.MINOR.PATCH".
CLUTTERPLAN_API std::string_view frameworkVersion();

}  // namespace clutterplan
