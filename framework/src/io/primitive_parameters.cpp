#include "clutterplan/io/primitive_parameters.hpp"

#include <fmt/format.h>

#include "io/yaml_reader.hpp"

namespace clutterplan {
namespace {

// The typed value of a raw scalar for declaration `d`, or the reason it has none.
std::variant<ParameterValue, std::string> convert(const RawParameter& raw, const ParameterDecl& d) {
  if (d.type == ParameterType::kString) return ParameterValue(raw.text);
  if (raw.quoted) {
    return fmt::format("expected a {}, got the string \"{}\"", toString(d.type), raw.text);
  }
  switch (d.type) {
    case ParameterType::kBool:
      if (raw.text == "true") return ParameterValue(true);
      if (raw.text == "false") return ParameterValue(false);
      return fmt::format("expected true or false, got '{}'", raw.text);
    case ParameterType::kInt: {
      std::int64_t value = 0;
      if (auto problem = detail::parseIntegerText(raw.text, value)) return *problem;
      return ParameterValue(value);
    }
    default: {
      double value = 0.0;
      if (auto problem = detail::parseNumberText(raw.text, value)) return *problem;
      return ParameterValue(value);
    }
  }
}

}  // namespace

std::optional<ParameterSet> resolvePrimitiveParameters(const Scene& scene, const std::string& primitive,
                                                       const std::vector<ParameterDecl>& declared,
                                                       Diagnostics& diagnostics) {
  ParameterSet set(declared);
  const auto it = scene.planner.params.find(primitive);
  if (it == scene.planner.params.end()) return set;
  bool ok = true;
  for (const auto& entry : it->second) {
    const std::string& name = entry.first;  // named, not bound: lambdas capture them (clang 14)
    const RawParameter& raw = entry.second;
    auto report = [&](const std::string& message) {
      diagnostics.add({Severity::kError, raw.file, raw.line, raw.column,
                       fmt::format("planner.params.{}.{}", primitive, name), message});
      ok = false;
    };
    const ParameterDecl* decl = nullptr;
    for (const auto& d : declared) {
      if (d.name == name) decl = &d;
    }
    if (decl == nullptr) {
      std::string known;
      for (const auto& d : declared) known += (known.empty() ? "" : ", ") + d.name;
      report(fmt::format("'{}' is not a parameter of primitive '{}' (declared: {})", name,
                         primitive, known.empty() ? "none" : known));
      continue;
    }
    auto value = convert(raw, *decl);
    if (auto* problem = std::get_if<std::string>(&value)) {
      report(*problem);
      continue;
    }
    if (auto problem = set.set(name, std::get<ParameterValue>(value))) {
      report(*problem);
    } else if (!decl->deprecated.empty()) {
      diagnostics.add({Severity::kWarning, raw.file, raw.line, raw.column,
                       fmt::format("planner.params.{}.{}", primitive, name),
                       fmt::format("'{}' is deprecated: {}", name, decl->deprecated)});
    }
  }
  if (!ok) return std::nullopt;
  return set;
}

}  // namespace clutterplan
