#pragma once
// The three tiers of checks (see docs/architecture.md):
//  - CLUTTERPLAN_INVARIANT: an internal invariant, always on; a failure is a bug and throws
//    InternalError.
//  - CLUTTERPLAN_DEBUG_ASSERT: the same, compiled only in debug builds, for hot loops.
//  - throw InputError / InvalidArgument: the user's input is wrong; the message shows the values.
#include <stdexcept>
#include <string>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// A bug in clutterplan: an invariant did not hold.
class CLUTTERPLAN_API InternalError : public std::logic_error {
 public:
  /// An error whose message is `what`.
  explicit InternalError(const std::string& what);
  ~InternalError() override;
};

/// A value handed to an API was out of its documented domain (e.g. a negative box size).
class CLUTTERPLAN_API InvalidArgument : public std::invalid_argument {
 public:
  /// An error whose message is `what`.
  explicit InvalidArgument(const std::string& what);
  ~InvalidArgument() override;
};

/// Throws InternalError with the failed `condition`, its `file` and `line`, and `message`: what
/// CLUTTERPLAN_INVARIANT calls when its condition is false.
[[noreturn]] CLUTTERPLAN_API void throwInternalError(const char* condition, const char* file, int line,
                                                     const std::string& message);

}  // namespace clutterplan

#define CLUTTERPLAN_INVARIANT(condition, message)                                       \
  do {                                                                                  \
    if (!(condition)) ::clutterplan::throwInternalError(#condition, __FILE__, __LINE__, \
                                                        (message));                     \
  } while (false)

#ifdef NDEBUG
#define CLUTTERPLAN_DEBUG_ASSERT(condition, message) \
  do {                                               \
  } while (false)
#else
#define CLUTTERPLAN_DEBUG_ASSERT(condition, message) CLUTTERPLAN_INVARIANT(condition, message)
#endif
