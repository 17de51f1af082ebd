#pragma once
// Located messages about input files, formatted so editors can jump to them:
//   FILE:LINE:COL: error: KEY.PATH: MESSAGE
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

/// Whether a diagnostic stops its input from loading (an error) or not (a warning).
enum class Severity { kError, kWarning };

/// One located message about an input file.
struct CLUTTERPLAN_API Diagnostic {
  Severity severity = Severity::kError;  ///< printed as "error" or "warning"
  std::string file;  ///< file name (displayName for text); empty when not about a file
  int line = 0;    ///< 1-based; 0 when unknown
  int column = 0;  ///< 1-based; 0 when unknown
  std::string path;  ///< key path, e.g. "objects[2].pose"; empty for the whole file
  std::string message;  ///< the message itself, without location or key path

  /// The one line "FILE:LINE:COL: error: KEY.PATH: MESSAGE", without the parts that are empty or
  /// unknown; file, path and message are escaped (printable()) so that it stays one line.
  std::string format() const;
};

/// Every diagnostic of one load, in the order found.
class CLUTTERPLAN_API Diagnostics {
 public:
  /// Appends a diagnostic.
  void add(Diagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }
  /// Every diagnostic, in the order added (or sorted by sortByLocation()).
  const std::vector<Diagnostic>& items() const { return items_; }
  /// How many of the diagnostics are errors (warnings not counted).
  std::size_t errorCount() const;
  /// True if any diagnostic is an error.
  bool hasErrors() const { return errorCount() > 0; }
  /// Orders diagnostics by line and column (those without a location first), keeping the order
  /// of equal locations, so they read top to bottom like the file.
  void sortByLocation();
  /// One formatted line per diagnostic.
  std::string format() const;

 private:
  std::vector<Diagnostic> items_;
};

/// Thrown by the *OrThrow loaders; carries every diagnostic, not only the first.
class CLUTTERPLAN_API InputError : public std::exception {
 public:
  /// Takes the diagnostics; what() is their formatted lines.
  explicit InputError(Diagnostics diagnostics);
  ~InputError() override;
  /// Every diagnostic formatted, one per line (Diagnostics::format() without the last newline).
  const char* what() const noexcept override { return text_.c_str(); }
  /// The diagnostics it was thrown with.
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
  std::string text_;
};

}  // namespace clutterplan
