#pragma once
// A fixture for docs.api_reference_detects_undocumented: one documented function and one that is
// not, which the API reference's configuration must refuse.

namespace clutterplan {

/// Documented: the reference accepts it.
int documentedFunction();

int undocumentedFunction();

}  // namespace clutterplan
