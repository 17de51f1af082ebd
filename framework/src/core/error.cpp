#include "clutterplan/core/error.hpp"

#include <fmt/format.h>

namespace clutterplan {

InternalError::InternalError(const std::string& what) : std::logic_error(what) {}
InternalError::~InternalError() = default;

InvalidArgument::InvalidArgument(const std::string& what) : std::invalid_argument(what) {}
InvalidArgument::~InvalidArgument() = default;

void throwInternalError(const char* condition, const char* file, int line,
                        const std::string& message) {
  throw InternalError(fmt::format("internal error at {}:{}: {} ({}); please report this bug", file,
                                  line, message, condition));
}

}  // namespace clutterplan
