#pragma once
// Strict, error-collecting reading of yaml-cpp nodes into typed values. Every reader returns
// nullopt after recording a located diagnostic, so one pass reports every problem of a file.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "clutterplan/geometry/pose2.hpp"
#include "clutterplan/io/diagnostics.hpp"

namespace clutterplan::detail {

/// The file being read, its diagnostics, and where each key path was found.
class YamlContext {
 public:
  YamlContext(std::string file, Diagnostics& diagnostics)
      : file_(std::move(file)), diagnostics_(diagnostics) {}

  const std::string& file() const { return file_; }
  void error(const YAML::Mark& mark, const std::string& path, const std::string& message);
  void warning(const YAML::Mark& mark, const std::string& path, const std::string& message);
  void error(const YAML::Node& node, const std::string& path, const std::string& message) {
    error(node.Mark(), path, message);
  }

  /// Remembers where a key path's value starts, for later semantic checks.
  void remember(const std::string& path, const YAML::Mark& mark) { marks_[path] = mark; }
  /// The mark of `path` or of its nearest remembered ancestor.
  YAML::Mark markOf(const std::string& path) const;

 private:
  std::string file_;
  Diagnostics& diagnostics_;
  std::map<std::string, YAML::Mark> marks_;
};

/// Describes a YAML node's kind for messages: "a mapping", "the string \"abc\"", …
std::string describe(const YAML::Node& node);

/// Reads the keys of one mapping: reports duplicates at once and unknown keys in finish().
class MappingReader {
 public:
  MappingReader(YamlContext& context, const YAML::Node& node, std::string path);

  bool isMapping() const { return isMapping_; }
  const std::string& path() const { return path_; }
  std::string childPath(const std::string& key) const;
  const YAML::Node& node() const { return node_; }

  /// The value of `key`, or nullopt if absent. Marks the key as known.
  std::optional<YAML::Node> optional(const std::string& key);
  /// The value of `key`; if absent, reports "missing required key" at the mapping.
  std::optional<YAML::Node> required(const std::string& key, const std::string& expected);
  /// The value of `key`, or nullopt: a key this mapping accepts without listing it among the keys
  /// allowed here (a section another loader reads, such as a push file's `push`).
  std::optional<YAML::Node> tolerated(const std::string& key);
  /// Reports every key that was never asked for, with the list of allowed keys and the allowed
  /// key it is likely a typo of.
  void finish();
  /// Takes every key as known: for a mapping whose other keys mean nothing once one is wrong
  /// (a shape of an unknown type), so that finish() adds no misleading errors.
  void acceptAll();

 private:
  YamlContext& context_;
  YAML::Node node_;
  std::string path_;
  bool isMapping_ = false;
  std::vector<std::pair<std::string, YAML::Node>> entries_;  // first occurrence of each key
  std::set<std::string> known_;
  std::set<std::string> tolerated_;
};

struct NumberRule {
  std::optional<double> min;           // inclusive
  std::optional<double> exclusiveMin;  // value must be greater
  std::optional<double> max;           // inclusive
  const char* hint = nullptr;          // appended to an out-of-range error ("in metres")

  static NumberRule any() { return {}; }
  static NumberRule positive() { return {std::nullopt, 0.0, std::nullopt}; }
  static NumberRule nonNegative() { return {0.0, std::nullopt, std::nullopt}; }
  static NumberRule between(double lo, double hi, const char* hint = nullptr) {
    return {lo, std::nullopt, hi, hint};
  }
  static NumberRule positiveUpTo(double hi, const char* hint = nullptr) {
    return {std::nullopt, 0.0, hi, hint};
  }
};

/// The hint for lengths: what a scene written in millimetres needs.
inline constexpr const char* kMetresHint = "scene lengths are in metres";

/// Strict scalar parsing shared by every reader: the reason the text is not a plain decimal
/// number (or integer), or nullopt with `value` set.
std::optional<std::string> parseNumberText(const std::string& text, double& value);
std::optional<std::string> parseIntegerText(const std::string& text, std::int64_t& value);

std::optional<double> readNumber(YamlContext& context, const YAML::Node& node,
                                 const std::string& path, NumberRule rule = {});
std::optional<std::int64_t> readInteger(YamlContext& context, const YAML::Node& node,
                                        const std::string& path, std::int64_t min,
                                        std::int64_t max);
std::optional<bool> readBool(YamlContext& context, const YAML::Node& node, const std::string& path);
/// A non-empty string scalar.
std::optional<std::string> readString(YamlContext& context, const YAML::Node& node,
                                      const std::string& path);
/// A sequence of exactly `count` numbers.
std::optional<std::vector<double>> readNumbers(YamlContext& context, const YAML::Node& node,
                                               const std::string& path, std::size_t count,
                                               NumberRule rule = {});
/// A sequence of numbers, entry i obeying rules[i].
std::optional<std::vector<double>> readNumbers(YamlContext& context, const YAML::Node& node,
                                               const std::string& path,
                                               const std::vector<NumberRule>& rules);
/// A pose [x, y, yaw_deg].
std::optional<Pose2> readPose(YamlContext& context, const YAML::Node& node, const std::string& path);
/// readPose for a pose a person wrote (objects, obstacles, the rest pose): also warns where the
/// yaw looks like radians (1.57, 3.14, 0.785), naming the angle in degrees.
std::optional<Pose2> readScenePose(YamlContext& context, const YAML::Node& node,
                                   const std::string& path);

/// Reads a sequence, calling `item(node, path)` for each element.
bool readSequence(YamlContext& context, const YAML::Node& node, const std::string& path,
                  const std::function<void(const YAML::Node&, const std::string&)>& item);

}  // namespace clutterplan::detail
