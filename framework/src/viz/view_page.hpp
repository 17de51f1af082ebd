#pragma once
// The viewer's page (private to viz): HTML, CSS and script in one file, the data embedded.
#include <string>

namespace clutterplan::detail {

/// The whole page around `dataJson` (renderViewHtml's data; plan_view.cpp documents its keys).
std::string viewPage(const std::string& dataJson);

}  // namespace clutterplan::detail
