#include "io/yaml_reader.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <string_view>

#include "clutterplan/core/text.hpp"
#include "clutterplan/io/scene_limits.hpp"

namespace clutterplan::detail {
namespace {

bool isQuoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// A digit right after a leading zero ("012"): YAML 1.1 reads it as octal, so it is ambiguous.
bool hasAmbiguousLeadingZero(const std::string& text) {
  std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  return text.size() > i + 1 && text[i] == '0' && std::isdigit(static_cast<unsigned char>(text[i + 1]));
}

std::string formatNumber(double value) { return fmt::format("{}", value); }

Diagnostic makeDiagnostic(Severity severity, const std::string& file, const YAML::Mark& mark,
                          const std::string& path, const std::string& message) {
  Diagnostic d;
  d.severity = severity;
  d.file = file;
  if (mark.line >= 0) {
    d.line = mark.line + 1;
    d.column = mark.column + 1;
  }
  d.path = path;
  d.message = message;
  return d;
}

}  // namespace

void YamlContext::error(const YAML::Mark& mark, const std::string& path,
                        const std::string& message) {
  diagnostics_.add(makeDiagnostic(Severity::kError, file_, mark, path, message));
}

void YamlContext::warning(const YAML::Mark& mark, const std::string& path,
                          const std::string& message) {
  diagnostics_.add(makeDiagnostic(Severity::kWarning, file_, mark, path, message));
}

YAML::Mark YamlContext::markOf(const std::string& path) const {
  std::string p = path;
  while (true) {
    if (auto it = marks_.find(p); it != marks_.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) break;
    p = p.substr(0, cut);
  }
  if (auto it = marks_.find(""); it != marks_.end()) return it->second;
  return YAML::Mark::null_mark();
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return isQuoted(node) ? fmt::format("the string \"{}\"", node.Scalar())
                            : fmt::format("'{}'", node.Scalar());
    case YAML::NodeType::Sequence:
      return fmt::format("a list of {}", node.size());
    case YAML::NodeType::Map:
      return "a mapping";
  }
  return "an unknown node";
}

MappingReader::MappingReader(YamlContext& context, const YAML::Node& node, std::string path)
    : context_(context), node_(node), path_(std::move(path)) {
  context_.remember(path_, node.Mark());
  if (!node.IsMap()) {
    context_.error(node, path_, fmt::format("expected a mapping, got {}", describe(node)));
    return;
  }
  isMapping_ = true;
  std::map<std::string, YAML::Mark> firstSeen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    // Copies: the iterator's value is a temporary pair, references into it would dangle.
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    if (!key.IsScalar()) {
      context_.error(key, path_, fmt::format("keys must be plain names, got {}", describe(key)));
      continue;
    }
    const std::string name = key.Scalar();
    if (auto seen = firstSeen.find(name); seen != firstSeen.end()) {
      context_.error(key, childPath(name),
                     fmt::format("duplicate key '{}' (first given at line {})", name,
                                 seen->second.line + 1));
      continue;
    }
    firstSeen.emplace(name, key.Mark());
    entries_.emplace_back(name, value);
    context_.remember(childPath(name), value.Mark().line >= 0 ? value.Mark() : key.Mark());
  }
}

std::string MappingReader::childPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::optional<YAML::Node> MappingReader::optional(const std::string& key) {
  known_.insert(key);
  for (const auto& [name, value] : entries_) {
    if (name == key) return value;
  }
  return std::nullopt;
}

std::optional<YAML::Node> MappingReader::tolerated(const std::string& key) {
  tolerated_.insert(key);
  for (const auto& [name, value] : entries_) {
    if (name == key) return value;
  }
  return std::nullopt;
}

std::optional<YAML::Node> MappingReader::required(const std::string& key,
                                                  const std::string& expected) {
  auto value = optional(key);
  if (!value && isMapping_) {
    context_.error(node_, path_.empty() ? key : childPath(key),
                   fmt::format("missing required key '{}' ({})", key, expected));
  }
  return value;
}

void MappingReader::finish() {
  if (!isMapping_) return;
  std::string allowed;
  for (const auto& key : known_) allowed += (allowed.empty() ? "" : ", ") + key;
  const std::vector<std::string> knownKeys(known_.begin(), known_.end());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node key = it->first;
    if (!key.IsScalar()) continue;
    const std::string name = key.Scalar();
    if (known_.count(name) == 0 && tolerated_.count(name) == 0) {
      const auto guess = closestMatch(name, knownKeys);
      context_.error(key, childPath(name),
                     fmt::format("unknown key '{}' ({}allowed here: {})", name,
                                 guess ? fmt::format("did you mean '{}'? ", *guess) : "", allowed));
    }
  }
}

void MappingReader::acceptAll() {
  for (const auto& entry : entries_) known_.insert(entry.first);
}

// "012" reads as octal in YAML 1.1: ambiguous, so rejected with a hint.
std::optional<std::string> leadingZeroProblem(const std::string& text) {
  if (!hasAmbiguousLeadingZero(text)) return std::nullopt;
  return fmt::format("'{}' has a leading zero, which YAML 1.1 reads as octal; write it without "
                     "the zero",
                     text);
}

std::optional<std::string> parseNumberText(const std::string& text, double& value) {
  const std::string lowered = lower(text);
  if (lowered.find("nan") != std::string::npos || lowered.find("inf") != std::string::npos) {
    return fmt::format("expected a finite number, got '{}'", text);
  }
  if (auto problem = leadingZeroProblem(text)) return problem;
  const char* begin = text.data() + (text.rfind('+', 0) == 0 ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr != end || begin == end) {
    return fmt::format("expected a number, got '{}'", text);
  }
  if (!std::isfinite(value)) return fmt::format("expected a finite number, got '{}'", text);
  return std::nullopt;
}

std::optional<std::string> parseIntegerText(const std::string& text, std::int64_t& value) {
  if (auto problem = leadingZeroProblem(text)) return problem;
  const char* begin = text.data() + (text.rfind('+', 0) == 0 ? 1 : 0);
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) return fmt::format("'{}' is out of range", text);
  if (ec != std::errc() || ptr != end || begin == end) {
    return fmt::format("expected an integer, got '{}'", text);
  }
  return std::nullopt;
}

namespace {

bool withinRule(const NumberRule& rule, double value) {
  return !(rule.min && value < *rule.min) && !(rule.exclusiveMin && !(value > *rule.exclusiveMin)) &&
         !(rule.max && value > *rule.max);
}

// The rule's hint in parentheses. A length ten or more times too large that would be in range
// read as millimetres or centimetres names that likely mistake ("60 mm is 0.06").
std::string outOfRangeHint(const NumberRule& rule, const std::string& text, double value) {
  if (!rule.hint) return {};
  std::vector<std::string> guesses;
  // By content: one string literal may have several addresses (clang gives each use its own).
  if (std::string_view(rule.hint) == kMetresHint && rule.max && *rule.max > 0.0 &&
      std::abs(value) >= 10.0 * *rule.max) {
    for (const auto& [unit, perMetre] : {std::pair{"mm", 1000.0}, std::pair{"cm", 100.0}}) {
      const double metres = value / perMetre;  // divided, so that 60 mm prints as 0.06
      if (withinRule(rule, metres)) {
        guesses.push_back(fmt::format("{} {} is {}", text, unit, formatNumber(metres)));
      }
    }
  }
  if (guesses.empty()) return fmt::format(" ({})", rule.hint);
  return fmt::format(" ({}: {})", rule.hint, fmt::join(guesses, ", "));
}

}  // namespace

std::optional<double> readNumber(YamlContext& context, const YAML::Node& node,
                                 const std::string& path, NumberRule rule) {
  if (!node.IsScalar() || isQuoted(node)) {
    context.error(node, path, fmt::format("expected a number, got {}", describe(node)));
    return std::nullopt;
  }
  const std::string text = node.Scalar();
  double value = 0.0;
  if (auto problem = parseNumberText(text, value)) {
    context.error(node, path, *problem);
    return std::nullopt;
  }
  const std::string hint = outOfRangeHint(rule, text, value);
  const bool below =
      (rule.exclusiveMin && !(value > *rule.exclusiveMin)) || (rule.min && value < *rule.min);
  if (rule.max && (below || value > *rule.max)) {  // a range: say both ends
    std::string expected;
    if (rule.min) {
      expected =
          fmt::format("must be from {} to {}", formatNumber(*rule.min), formatNumber(*rule.max));
    } else if (rule.exclusiveMin) {
      expected = fmt::format("must be greater than {} and at most {}",
                             formatNumber(*rule.exclusiveMin), formatNumber(*rule.max));
    } else {
      expected = fmt::format("must be at most {}", formatNumber(*rule.max));
    }
    context.error(node, path, fmt::format("{}, got {}{}", expected, text, hint));
    return std::nullopt;
  }
  if (rule.exclusiveMin && !(value > *rule.exclusiveMin)) {
    context.error(node, path,
                  fmt::format("must be greater than {}, got {}{}", formatNumber(*rule.exclusiveMin),
                              text, hint));
    return std::nullopt;
  }
  if (rule.min && value < *rule.min) {
    context.error(
        node, path,
        fmt::format("must be at least {}, got {}{}", formatNumber(*rule.min), text, hint));
    return std::nullopt;
  }
  if (rule.max && value > *rule.max) {
    context.error(node, path,
                  fmt::format("must be at most {}, got {}{}", formatNumber(*rule.max), text, hint));
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> readInteger(YamlContext& context, const YAML::Node& node,
                                        const std::string& path, std::int64_t min,
                                        std::int64_t max) {
  if (!node.IsScalar() || isQuoted(node)) {
    context.error(node, path, fmt::format("expected an integer, got {}", describe(node)));
    return std::nullopt;
  }
  std::int64_t value = 0;
  if (auto problem = parseIntegerText(node.Scalar(), value)) {
    context.error(node, path, *problem);
    return std::nullopt;
  }
  if (value < min || value > max) {
    context.error(node, path, fmt::format("must be in [{}, {}], got {}", min, max, value));
    return std::nullopt;
  }
  return value;
}

std::optional<bool> readBool(YamlContext& context, const YAML::Node& node, const std::string& path) {
  if (node.IsScalar() && !isQuoted(node)) {
    if (node.Scalar() == "true") return true;
    if (node.Scalar() == "false") return false;
  }
  context.error(node, path, fmt::format("expected true or false, got {}", describe(node)));
  return std::nullopt;
}

std::optional<std::string> readString(YamlContext& context, const YAML::Node& node,
                                      const std::string& path) {
  if (!node.IsScalar() || node.Scalar().empty()) {
    context.error(node, path, fmt::format("expected a non-empty string, got {}", describe(node)));
    return std::nullopt;
  }
  if (auto problem = textProblem(node.Scalar())) {
    context.error(node, path,
                  fmt::format("expected UTF-8 text without control characters: {}", *problem));
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<std::vector<double>> readNumbers(YamlContext& context, const YAML::Node& node,
                                               const std::string& path, std::size_t count,
                                               NumberRule rule) {
  return readNumbers(context, node, path, std::vector<NumberRule>(count, rule));
}

std::optional<std::vector<double>> readNumbers(YamlContext& context, const YAML::Node& node,
                                               const std::string& path,
                                               const std::vector<NumberRule>& rules) {
  const std::size_t count = rules.size();
  if (!node.IsSequence()) {
    context.error(node, path,
                  fmt::format("expected a list of {} numbers, got {}", count, describe(node)));
    return std::nullopt;
  }
  if (node.size() != count) {
    context.error(node, path, fmt::format("expected {} numbers, got {}", count, node.size()));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    auto value = readNumber(context, node[i], fmt::format("{}[{}]", path, i), rules[i]);
    ok = ok && value.has_value();
    values.push_back(value.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<Pose2> readPose(YamlContext& context, const YAML::Node& node, const std::string& path) {
  const NumberRule position =
      NumberRule::between(-limits::kMaxCoordinate, limits::kMaxCoordinate, kMetresHint);
  const NumberRule yaw = NumberRule::between(-limits::kMaxYawDeg, limits::kMaxYawDeg, "degrees");
  auto values = readNumbers(context, node, path, {position, position, yaw});
  if (!values) return std::nullopt;
  return Pose2::fromDegrees((*values)[0], (*values)[1], (*values)[2]);
}

namespace {

// The multiple of π/12 (15°) a yaw written in radians is likely meant as: a nonzero value within
// a turn, written with at most five decimals (generated scenes carry full precision) and within
// 0.005 of k·π/12; 0 when it does not look like radians. An integer is taken as degrees.
int radiansLookalike(const std::string& text, double yaw) {
  const auto point = text.find('.');
  if (point == std::string::npos || text.find_first_of("eE") != std::string::npos) return 0;
  if (text.size() - point - 1 > 5 || std::abs(yaw) > 2.0 * kPi + 0.005) return 0;
  const int k = static_cast<int>(std::lround(yaw / (kPi / 12.0)));
  if (k == 0 || std::abs(yaw - k * kPi / 12.0) > 0.005) return 0;
  return k;
}

// k·π/12 as a reduced fraction of π: "π/2", "-3π/4", "2π".
std::string radiansName(int k) {
  const int g = std::gcd(std::abs(k), 12);
  const int numerator = k / g;
  const int denominator = 12 / g;
  const std::string sign = numerator < 0 ? "-" : "";
  const std::string times = std::abs(numerator) == 1 ? "" : std::to_string(std::abs(numerator));
  const std::string over = denominator == 1 ? "" : fmt::format("/{}", denominator);
  return fmt::format("{}{}π{}", sign, times, over);
}

}  // namespace

std::optional<Pose2> readScenePose(YamlContext& context, const YAML::Node& node,
                                   const std::string& path) {
  auto pose = readPose(context, node, path);
  if (!pose) return pose;
  const YAML::Node yaw = node[2];
  double yawValue = 0.0;
  if (parseNumberText(yaw.Scalar(), yawValue)) return pose;  // cannot fail: readPose took it
  if (const int k = radiansLookalike(yaw.Scalar(), yawValue)) {
    context.warning(yaw.Mark(), path + "[2]",
                    fmt::format("yaw {} looks like radians ({}); poses take the yaw in degrees: "
                                "write {} for that angle",
                                yaw.Scalar(), radiansName(k), k * 15));
  }
  return pose;
}

bool readSequence(YamlContext& context, const YAML::Node& node, const std::string& path,
                  const std::function<void(const YAML::Node&, const std::string&)>& item) {
  if (!node.IsSequence()) {
    context.error(node, path, fmt::format("expected a list, got {}", describe(node)));
    return false;
  }
  for (std::size_t i = 0; i < node.size(); ++i) {
    const std::string itemPath = fmt::format("{}[{}]", path, i);
    context.remember(itemPath, node[i].Mark());
    item(node[i], itemPath);
  }
  return true;
}

}  // namespace clutterplan::detail
