#pragma once
// Located messages about input files, formatted so editors can jump to them:
//   FILE:LINE:COL: error: KEY.PATH: MESSAGE
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

enum class Severity { kError, kWarning };

struct CLUTTERPLAN_API Diagnostic {
  Severity severity = Severity::kError;
  std::string file;
  int line = 0;    ///< 1-based; 0 when unknown
  int column = 0;  ///< 1-based; 0 when unknown
  std::string path;  ///< key path, e.g. "objects[2].pose"; empty for the whole file
  std::string message;

  std::string format() const;
};

/// Every diagnostic of one load, in the order found.
class CLUTTERPLAN_API Diagnostics {
 public:
  void add(Diagnostic diagnostic) { items_.push_back(std::move(diagnostic)); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::size_t errorCount() const;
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
  explicit InputError(Diagnostics diagnostics);
  ~InputError() override;
  const char* what() const noexcept override { return text_.c_str(); }
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
  std::string text_;
};

}  // namespace clutterplan
