#include "clutterplan/io/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <tuple>

#include "clutterplan/core/text.hpp"

namespace clutterplan {

std::string Diagnostic::format() const {
  // Whatever a file held is escaped: one diagnostic is one line, whatever bytes it quotes.
  std::string out = printable(file);
  if (line > 0) out += fmt::format(":{}:{}", line, column);
  if (!out.empty()) out += ": ";  // a diagnostic about no file (e.g. a plugin) starts bare
  out += severity == Severity::kError ? "error: " : "warning: ";
  if (!path.empty()) out += printable(path) + ": ";
  out += printable(message);
  return out;
}

std::size_t Diagnostics::errorCount() const {
  std::size_t count = 0;
  for (const auto& d : items_) count += d.severity == Severity::kError ? 1 : 0;
  return count;
}

void Diagnostics::sortByLocation() {
  std::stable_sort(items_.begin(), items_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.column) < std::tie(b.line, b.column);
  });
}

std::string Diagnostics::format() const {
  std::string out;
  for (const auto& d : items_) out += d.format() + "\n";
  return out;
}

InputError::InputError(Diagnostics diagnostics)
    : diagnostics_(std::move(diagnostics)), text_(diagnostics_.format()) {
  if (!text_.empty() && text_.back() == '\n') text_.pop_back();
}
InputError::~InputError() = default;

}  // namespace clutterplan
