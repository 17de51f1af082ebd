#pragma once
// Declared parameters of extension points (action primitives, checkers): each has a name, a
// type, a default, an optional range and a description, so scene files can be validated against
// them and `clutterplan plugins` can list them.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "clutterplan/core/export.hpp"

namespace clutterplan {

enum class ParameterType { kDouble, kInt, kBool, kString };

CLUTTERPLAN_API const char* toString(ParameterType type);

using ParameterValue = std::variant<double, std::int64_t, bool, std::string>;

/// Formats a value as it would be written in YAML.
CLUTTERPLAN_API std::string formatParameterValue(const ParameterValue& value);

struct CLUTTERPLAN_API ParameterDecl {
  std::string name;
  ParameterType type = ParameterType::kDouble;
  ParameterValue defaultValue = 0.0;
  std::optional<double> min;  ///< inclusive, numbers only
  std::optional<double> max;  ///< inclusive, numbers only
  std::string description;    ///< one sentence, with the unit
  /// Non-empty for a parameter kept only so that old scenes still load: why, and what to do
  /// instead. Setting it gives a located warning.
  std::string deprecated;

  static ParameterDecl real(std::string name, double defaultValue, std::optional<double> min,
                            std::optional<double> max, std::string description);
  static ParameterDecl integer(std::string name, std::int64_t defaultValue,
                               std::optional<double> min, std::optional<double> max,
                               std::string description);
  static ParameterDecl boolean(std::string name, bool defaultValue, std::string description);
  /// This declaration, marked deprecated (see `deprecated`).
  ParameterDecl deprecatedBecause(std::string why) && {
    deprecated = std::move(why);
    return std::move(*this);
  }

  /// Why `value` is not acceptable for this declaration (wrong type, out of range), or nullopt.
  std::optional<std::string> check(const ParameterValue& value) const;
};

/// Values for a list of declarations: every declared name has a value (its default unless set).
class CLUTTERPLAN_API ParameterSet {
 public:
  ParameterSet() = default;
  explicit ParameterSet(std::vector<ParameterDecl> declarations);

  /// Sets a declared parameter. Returns why not (undeclared name, wrong type, out of range).
  std::optional<std::string> set(const std::string& name, const ParameterValue& value);

  double getDouble(const std::string& name) const;
  std::int64_t getInt(const std::string& name) const;
  bool getBool(const std::string& name) const;
  const std::string& getString(const std::string& name) const;

  const std::vector<ParameterDecl>& declarations() const { return declarations_; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }

 private:
  const ParameterValue& valueOf(const std::string& name, ParameterType type) const;

  std::vector<ParameterDecl> declarations_;
  std::map<std::string, ParameterValue> values_;
};

}  // namespace clutterplan
