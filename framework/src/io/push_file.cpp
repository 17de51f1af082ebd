#include "clutterplan/io/push_file.hpp"

#include <fmt/format.h>

#include "io/scene_reader.hpp"

namespace clutterplan {
namespace {

// Longest push accepted [m]; the pre-computed database covers 0.5 m by default.
constexpr double kMaxPushDistance = 10.0;

std::optional<PushSpec> readPush(detail::YamlContext& context, const YAML::Node& node) {
  detail::MappingReader reader(context, node, "push");
  if (!reader.isMapping()) return std::nullopt;
  PushSpec spec;
  bool ok = true;
  if (auto start = reader.required("start", "hand start pose [x, y, yaw_deg] in the world")) {
    auto pose = detail::readPose(context, *start, "push.start");
    ok = ok && pose.has_value();
    if (pose) spec.X_WH0 = *pose;
  } else {
    ok = false;
  }
  if (auto distance = reader.required("distance", "hand travel in metres")) {
    auto value = detail::readNumber(context, *distance, "push.distance",
                                    {std::nullopt, 0.0, kMaxPushDistance});
    ok = ok && value.has_value();
    if (value) spec.distance = *value;
  } else {
    ok = false;
  }
  if (auto stop = reader.optional("stop_when_graspable")) {
    auto value = detail::readBool(context, *stop, "push.stop_when_graspable");
    ok = ok && value.has_value();
    if (value) spec.stopWhenGraspable = *value;
  }
  reader.finish();
  if (!ok) return std::nullopt;
  return spec;
}

}  // namespace

PushFileLoadResult loadPushFileString(const std::string& yaml, const std::string& displayName) {
  PushFileLoadResult result;
  std::optional<Scene> scene;
  std::optional<PushSpec> push;
  detail::readSceneDocument(
      yaml, displayName, "push", result.diagnostics,
      [&](detail::YamlContext& context, detail::MappingReader& reader, std::optional<Scene>& read) {
        scene = std::move(read);
        if (auto node = reader.required("push", "{start: [x, y, yaw_deg], distance: metres}")) {
          push = readPush(context, *node);
        }
      });
  if (!result.diagnostics.hasErrors() && scene && push) result.file = PushFile{*scene, *push};
  return result;
}

PushFileLoadResult loadPushFile(const std::filesystem::path& file) {
  return detail::loadFromFile<PushFileLoadResult>(file, loadPushFileString);
}

}  // namespace clutterplan
