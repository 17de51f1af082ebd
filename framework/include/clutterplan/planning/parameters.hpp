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

/// The type of a parameter's value: a number, an integer, a boolean or a string.
enum class ParameterType { kDouble, kInt, kBool, kString };

/// The type's name in messages and listings: "number", "integer", "boolean" or "string".
CLUTTERPLAN_API const char* toString(ParameterType type);

/// A parameter's value: one alternative per ParameterType, in the same order.
using ParameterValue = std::variant<double, std::int64_t, bool, std::string>;

/// Formats a value as it would be written in YAML.
CLUTTERPLAN_API std::string formatParameterValue(const ParameterValue& value);

/// One declared parameter, against which the values set are checked (check()).
struct CLUTTERPLAN_API ParameterDecl {
  std::string name;  ///< unique within a declaration list; the key a scene sets
  ParameterType type = ParameterType::kDouble;  ///< of values; an integer passes for kDouble
  ParameterValue defaultValue = 0.0;            ///< the value until one is set; must pass check()
  std::optional<double> min;  ///< inclusive, numbers only
  std::optional<double> max;  ///< inclusive, numbers only
  std::string description;    ///< one sentence, with the unit
  /// Non-empty for a parameter kept only so that old scenes still load: why, and what to do
  /// instead. Setting it gives a located warning.
  std::string deprecated;

  /// A number parameter (kDouble), with an optional range.
  static ParameterDecl real(std::string name, double defaultValue, std::optional<double> min,
                            std::optional<double> max, std::string description);
  /// An integer parameter (kInt), with an optional range.
  static ParameterDecl integer(std::string name, std::int64_t defaultValue,
                               std::optional<double> min, std::optional<double> max,
                               std::string description);
  /// A boolean parameter (kBool).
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
  /// Every declaration at its default. Throws InvalidArgument on a default that fails its
  /// check() or a name declared twice.
  explicit ParameterSet(std::vector<ParameterDecl> declarations);

  /// Sets a declared parameter. Returns why not (undeclared name, wrong type, out of range).
  std::optional<std::string> set(const std::string& name, const ParameterValue& value);

  /// The value of a number parameter. Throws InvalidArgument if `name` is not declared or is
  /// of another type.
  double getDouble(const std::string& name) const;
  /// As getDouble(), for an integer parameter.
  std::int64_t getInt(const std::string& name) const;
  /// As getDouble(), for a boolean parameter.
  bool getBool(const std::string& name) const;
  /// As getDouble(), for a string parameter.
  const std::string& getString(const std::string& name) const;

  /// The declarations, in the order given.
  const std::vector<ParameterDecl>& declarations() const { return declarations_; }
  /// Every declared name's current value.
  const std::map<std::string, ParameterValue>& values() const { return values_; }

 private:
  const ParameterValue& valueOf(const std::string& name, ParameterType type) const;

  std::vector<ParameterDecl> declarations_;
  std::map<std::string, ParameterValue> values_;
};

}  // namespace clutterplan
