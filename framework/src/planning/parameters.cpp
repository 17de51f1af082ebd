#include "clutterplan/planning/parameters.hpp"

#include <fmt/format.h>

#include <cmath>

#include "clutterplan/core/error.hpp"

namespace clutterplan {
namespace {

std::optional<double> numeric(const ParameterValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&value)) return static_cast<double>(*i);
  return std::nullopt;
}

ParameterType typeOf(const ParameterValue& value) {
  switch (value.index()) {
    case 0:
      return ParameterType::kDouble;
    case 1:
      return ParameterType::kInt;
    case 2:
      return ParameterType::kBool;
    default:
      return ParameterType::kString;
  }
}

}  // namespace

const char* toString(ParameterType type) {
  switch (type) {
    case ParameterType::kDouble:
      return "number";
    case ParameterType::kInt:
      return "integer";
    case ParameterType::kBool:
      return "boolean";
    case ParameterType::kString:
      return "string";
  }
  return "unknown";
}

std::string formatParameterValue(const ParameterValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else {
          return fmt::format("{}", v);
        }
      },
      value);
}

ParameterDecl ParameterDecl::real(std::string name, double defaultValue, std::optional<double> min,
                                  std::optional<double> max, std::string description) {
  return {std::move(name), ParameterType::kDouble, defaultValue, min, max, std::move(description),
          {}};
}

ParameterDecl ParameterDecl::integer(std::string name, std::int64_t defaultValue,
                                     std::optional<double> min, std::optional<double> max,
                                     std::string description) {
  return {std::move(name), ParameterType::kInt, defaultValue, min, max, std::move(description), {}};
}

ParameterDecl ParameterDecl::boolean(std::string name, bool defaultValue, std::string description) {
  return {std::move(name), ParameterType::kBool, defaultValue, std::nullopt, std::nullopt,
          std::move(description), {}};
}

std::optional<std::string> ParameterDecl::check(const ParameterValue& value) const {
  const ParameterType given = typeOf(value);
  const bool intForDouble = type == ParameterType::kDouble && given == ParameterType::kInt;
  if (given != type && !intForDouble) {
    return fmt::format("expected a {}, got {} '{}'", toString(type), toString(given),
                       formatParameterValue(value));
  }
  if (auto number = numeric(value)) {
    if (!std::isfinite(*number)) return fmt::format("expected a finite number, got {}", *number);
    if (min && *number < *min) return fmt::format("must be at least {}, got {}", *min, *number);
    if (max && *number > *max) return fmt::format("must be at most {}, got {}", *max, *number);
  }
  return std::nullopt;
}

ParameterSet::ParameterSet(std::vector<ParameterDecl> declarations)
    : declarations_(std::move(declarations)) {
  for (const auto& d : declarations_) {
    if (auto problem = d.check(d.defaultValue)) {
      throw InvalidArgument(fmt::format("default of parameter '{}' is invalid: {}", d.name, *problem));
    }
    if (!values_.emplace(d.name, d.defaultValue).second) {
      throw InvalidArgument(fmt::format("parameter '{}' is declared twice", d.name));
    }
  }
}

std::optional<std::string> ParameterSet::set(const std::string& name, const ParameterValue& value) {
  for (const auto& d : declarations_) {
    if (d.name != name) continue;
    if (auto problem = d.check(value)) return problem;
    if (d.type == ParameterType::kDouble) {
      values_[name] = *numeric(value);
    } else {
      values_[name] = value;
    }
    return std::nullopt;
  }
  std::string known;
  for (const auto& d : declarations_) known += (known.empty() ? "" : ", ") + d.name;
  return fmt::format("unknown parameter '{}' (declared: {})", name, known.empty() ? "none" : known);
}

const ParameterValue& ParameterSet::valueOf(const std::string& name, ParameterType type) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw InvalidArgument(fmt::format("no parameter '{}' is declared", name));
  if (typeOf(it->second) != type) {
    throw InvalidArgument(fmt::format("parameter '{}' is a {}, not a {}", name,
                                      toString(typeOf(it->second)), toString(type)));
  }
  return it->second;
}

double ParameterSet::getDouble(const std::string& name) const {
  return std::get<double>(valueOf(name, ParameterType::kDouble));
}
std::int64_t ParameterSet::getInt(const std::string& name) const {
  return std::get<std::int64_t>(valueOf(name, ParameterType::kInt));
}
bool ParameterSet::getBool(const std::string& name) const {
  return std::get<bool>(valueOf(name, ParameterType::kBool));
}
const std::string& ParameterSet::getString(const std::string& name) const {
  return std::get<std::string>(valueOf(name, ParameterType::kString));
}

}  // namespace clutterplan
