#include "clutterplan/experiments/bench_part.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

#include "clutterplan/core/error.hpp"
#include "clutterplan/experiments/scene_complexity.hpp"

namespace clutterplan {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kPartKind = "bench_part";

Json generatorJson(const SceneGeneratorOptions& g) {
  Json out = {{"objects", g.objects},   {"area_x", g.areaX},
              {"area_y", g.areaY},      {"seed", g.seed},
              {"shelf", g.shelf},       {"max_attempts_per_object", g.maxAttemptsPerObject},
              {"uncertainty", nullptr}, {"uncertainty_samples", g.uncertaintySamples}};
  if (g.uncertainty) {
    out["uncertainty"] = {g.uncertainty->sigmaX, g.uncertainty->sigmaY, g.uncertainty->sigmaYaw};
  }
  return out;
}

Json checkJson(const BenchCheckVerdict& c) {
  Json moved = Json::array();
  for (const auto& o : c.movedObjects) {
    moved.push_back({{"object", o.object},
                     {"pressure", toString(o.pressure)},
                     {"target", o.target},
                     {"position_error", o.positionError},
                     {"yaw_error_deg", o.yawErrorDeg},
                     {"yaw_checked", o.yawChecked}});
  }
  return {{"target_grasped", c.targetGrasped},
          {"agrees", c.agrees},
          {"contacts", c.contacts},
          {"perturbed_draws", c.perturbedDraws},
          {"perturbed_succeeded", c.perturbedSucceeded},
          {"moved_objects", std::move(moved)}};
}

Json runJson(const BenchRun& r) {
  Json out = {{"scene", r.scene},
              {"primitive", r.primitive},
              {"candidates", r.candidates},
              {"grasps_evaluated", r.graspsEvaluated},
              {"grasps_feasible", r.graspsFeasible},
              {"time_per_evaluation_s", r.timePerEvaluationS},
              {"rejections", r.rejections},
              {"predictions", r.predictions},
              {"fallbacks", r.fallbacks},
              {"evaluated_to_first", r.evaluatedToFirst},
              {"found", r.found},
              {"time_to_first_s", r.timeToFirstS},
              {"check", r.check ? checkJson(*r.check) : Json(nullptr)},
              {"differential", nullptr}};
  if (r.differential) {
    out["differential"] = {{"engine_feasible", r.differential->engineFeasible},
                           {"accepted_wrongly", r.differential->acceptedWrongly},
                           {"missed", r.differential->missed}};
  }
  return out;
}

// Reading: every field required and of its type; a problem names the file and the field's path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InvalidArgument(fmt::format("{}: {}: {}", file_, path, what));
  }

  const Json& field(const Json& object, const std::string& path, const char* key) const {
    if (!object.is_object()) fail(path, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(path, fmt::format("missing '{}'", key));
    return *it;
  }

  template <typename T>
  T get(const Json& object, const std::string& path, const char* key) const {
    const Json& value = field(object, path, key);
    const std::string at = fmt::format("{}.{}", path, key);
    if constexpr (std::is_same_v<T, bool>) {
      if (!value.is_boolean()) fail(at, "expected true or false");
    } else if constexpr (std::is_integral_v<T>) {
      if (!value.is_number_integer()) fail(at, "expected an integer");
      if constexpr (std::is_unsigned_v<T>) {
        if (value.is_number_unsigned()) return value.get<T>();
        if (value.get<std::int64_t>() < 0) fail(at, "expected a non-negative integer");
      } else if (value.is_number_unsigned() &&
                 value.get<std::uint64_t>() >
                     static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
        fail(at, "integer out of range");
      }
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!value.is_number()) fail(at, "expected a number");
    } else {
      if (!value.is_string()) fail(at, "expected a string");
    }
    return value.get<T>();
  }

  const Json& array(const Json& object, const std::string& path, const char* key) const {
    const Json& value = field(object, path, key);
    if (!value.is_array()) fail(fmt::format("{}.{}", path, key), "expected a list");
    return value;
  }

 private:
  std::string file_;
};

SceneGeneratorOptions readGenerator(const Reader& in, const Json& j, const std::string& path) {
  SceneGeneratorOptions g;
  g.objects = in.get<int>(j, path, "objects");
  g.areaX = in.get<double>(j, path, "area_x");
  g.areaY = in.get<double>(j, path, "area_y");
  g.seed = in.get<std::uint64_t>(j, path, "seed");
  g.shelf = in.get<bool>(j, path, "shelf");
  g.maxAttemptsPerObject = in.get<int>(j, path, "max_attempts_per_object");
  g.uncertaintySamples = in.get<int>(j, path, "uncertainty_samples");
  const Json& u = in.field(j, path, "uncertainty");
  if (!u.is_null()) {
    if (!u.is_array() || u.size() != 3 || !u[0].is_number() || !u[1].is_number() ||
        !u[2].is_number()) {
      in.fail(path + ".uncertainty", "expected null or three numbers");
    }
    g.uncertainty = PoseUncertainty{u[0].get<double>(), u[1].get<double>(), u[2].get<double>()};
  }
  return g;
}

BenchCheckVerdict readCheck(const Reader& in, const Json& j, const std::string& path) {
  BenchCheckVerdict c;
  c.targetGrasped = in.get<bool>(j, path, "target_grasped");
  c.agrees = in.get<bool>(j, path, "agrees");
  c.contacts = in.get<int>(j, path, "contacts");
  c.perturbedDraws = in.get<int>(j, path, "perturbed_draws");
  c.perturbedSucceeded = in.get<int>(j, path, "perturbed_succeeded");
  const Json& moved = in.array(j, path, "moved_objects");
  for (std::size_t i = 0; i < moved.size(); ++i) {
    const std::string at = fmt::format("{}.moved_objects[{}]", path, i);
    BenchObjectError o;
    o.object = in.get<std::string>(moved[i], at, "object");
    const auto pressure = pressureFromString(in.get<std::string>(moved[i], at, "pressure"));
    if (!pressure) in.fail(at + ".pressure", "expected uniform, periphery or center");
    o.pressure = *pressure;
    o.target = in.get<bool>(moved[i], at, "target");
    o.positionError = in.get<double>(moved[i], at, "position_error");
    o.yawErrorDeg = in.get<double>(moved[i], at, "yaw_error_deg");
    o.yawChecked = in.get<bool>(moved[i], at, "yaw_checked");
    c.movedObjects.push_back(std::move(o));
  }
  return c;
}

BenchRun readRun(const Reader& in, const Json& j, const std::string& path) {
  BenchRun r;
  r.scene = in.get<int>(j, path, "scene");
  r.primitive = in.get<std::string>(j, path, "primitive");
  r.candidates = in.get<int>(j, path, "candidates");
  r.graspsEvaluated = in.get<int>(j, path, "grasps_evaluated");
  r.graspsFeasible = in.get<int>(j, path, "grasps_feasible");
  r.timePerEvaluationS = in.get<double>(j, path, "time_per_evaluation_s");
  const Json& rejections = in.field(j, path, "rejections");
  if (!rejections.is_object()) in.fail(path + ".rejections", "expected an object");
  for (const auto& [reason, count] : rejections.items()) {
    r.rejections[reason] = in.get<int>(rejections, path + ".rejections", reason.c_str());
    (void)count;
  }
  r.predictions = in.get<long>(j, path, "predictions");
  r.fallbacks = in.get<long>(j, path, "fallbacks");
  r.evaluatedToFirst = in.get<int>(j, path, "evaluated_to_first");
  r.found = in.get<bool>(j, path, "found");
  r.timeToFirstS = in.get<double>(j, path, "time_to_first_s");
  if (const Json& c = in.field(j, path, "check"); !c.is_null()) {
    r.check = readCheck(in, c, path + ".check");
  }
  if (const Json& d = in.field(j, path, "differential"); !d.is_null()) {
    const std::string at = path + ".differential";
    r.differential =
        BenchDifferential{in.get<int>(d, at, "engine_feasible"),
                          in.get<int>(d, at, "accepted_wrongly"), in.get<int>(d, at, "missed")};
  }
  return r;
}

// Why two parts cannot be one benchmark, or empty.
std::string mismatch(const BenchPart& a, const BenchPart& b) {
  if (a.summary.command != b.summary.command) {
    return fmt::format("another command ('{}' and '{}')", a.summary.command, b.summary.command);
  }
  if (a.summary.version != b.summary.version) {
    return fmt::format("another clutterplan version ({} and {})", a.summary.version,
                       b.summary.version);
  }
  if (a.result.shard.count != b.result.shard.count) {
    return fmt::format("another shard count ({} and {})", a.result.shard.count,
                       b.result.shard.count);
  }
  if (a.result.sceneCount != b.result.sceneCount || a.result.primitives != b.result.primitives ||
      a.result.checked != b.result.checked || a.result.differential != b.result.differential ||
      a.result.pushModel != b.result.pushModel) {
    return "other scenes, primitives, checks or push predictions";
  }
  return {};
}

}  // namespace

std::string benchPartJson(const BenchPart& part) {
  const BenchResult& r = part.result;
  Json scenes = Json::array();
  for (const auto& s : r.scenes) {
    scenes.push_back({{"index", s.index},
                      {"seed", s.seed},
                      {"name", s.name},
                      {"objects", s.objects},
                      {"static_grasps", s.staticGrasps}});
  }
  Json runs = Json::array();
  for (const auto& run : r.runs) runs.push_back(runJson(run));
  const BenchSummaryContext& c = part.summary;
  Json out = {{"schema_version", kBenchPartSchemaVersion},
              {"kind", kPartKind},
              {"shard", {r.shard.index + 1, r.shard.count}},
              {"context",
               {{"command", c.command},
                {"machine", c.machine},
                {"host", part.host},
                {"start_time", c.startTime},
                {"version", c.version},
                {"precomputation", c.precomputation},
                {"total_seconds", c.totalSeconds},
                {"peak_resident_bytes", c.peakResidentBytes},
                {"most_complex", c.mostComplex}}},
              {"result",
               {{"scene_count", r.sceneCount},
                {"primitives", r.primitives},
                {"checked", r.checked},
                {"differential", r.differential},
                {"generator", generatorJson(r.generator)},
                {"threads", r.threads},
                {"push_model", r.pushModel},
                {"preparation_seconds", r.preparationSeconds},
                {"run_seconds", r.runSeconds},
                {"scenes", std::move(scenes)},
                {"runs", std::move(runs)}}}};
  return out.dump() + "\n";
}

BenchPart readBenchPart(const std::string& text, const std::string& file) {
  const Reader in(file);
  Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) in.fail("(document)", "not JSON");
  if (in.get<std::string>(j, "(document)", "kind") != kPartKind) {
    in.fail("kind", fmt::format("expected '{}': a bench part written by bench --shard", kPartKind));
  }
  if (const int version = in.get<int>(j, "(document)", "schema_version");
      version != kBenchPartSchemaVersion) {
    in.fail("schema_version", fmt::format("this clutterplan reads version {}, the file is version "
                                          "{}: merge with the clutterplan that wrote it",
                                          kBenchPartSchemaVersion, version));
  }
  BenchPart part;
  BenchResult& r = part.result;
  const Json& shard = in.array(j, "(document)", "shard");
  if (shard.size() != 2 || !shard[0].is_number_integer() || !shard[1].is_number_integer() ||
      shard[1].get<int>() < 1 || shard[0].get<int>() < 1 ||
      shard[0].get<int>() > shard[1].get<int>()) {
    in.fail("shard", "expected [K, N] with 1 <= K <= N");
  }
  r.shard = {shard[0].get<int>() - 1, shard[1].get<int>()};
  const Json& c = in.field(j, "(document)", "context");
  part.summary.command = in.get<std::string>(c, "context", "command");
  part.summary.machine = in.get<std::string>(c, "context", "machine");
  part.host = in.get<std::string>(c, "context", "host");
  part.summary.startTime = in.get<std::string>(c, "context", "start_time");
  part.summary.version = in.get<std::string>(c, "context", "version");
  part.summary.precomputation = in.get<std::string>(c, "context", "precomputation");
  part.summary.totalSeconds = in.get<double>(c, "context", "total_seconds");
  part.summary.peakResidentBytes = in.get<std::uint64_t>(c, "context", "peak_resident_bytes");
  part.summary.mostComplex = in.get<std::size_t>(c, "context", "most_complex");
  const Json& res = in.field(j, "(document)", "result");
  r.sceneCount = in.get<int>(res, "result", "scene_count");
  for (const Json& p : in.array(res, "result", "primitives")) {
    if (!p.is_string()) in.fail("result.primitives", "expected names");
    r.primitives.push_back(p.get<std::string>());
  }
  r.checked = in.get<bool>(res, "result", "checked");
  r.differential = in.get<bool>(res, "result", "differential");
  r.generator = readGenerator(in, in.field(res, "result", "generator"), "result.generator");
  r.threads = in.get<int>(res, "result", "threads");
  r.pushModel = in.get<std::string>(res, "result", "push_model");
  r.preparationSeconds = in.get<double>(res, "result", "preparation_seconds");
  r.runSeconds = in.get<double>(res, "result", "run_seconds");
  const Json& scenes = in.array(res, "result", "scenes");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    const std::string at = fmt::format("result.scenes[{}]", i);
    BenchScene s;
    s.index = in.get<int>(scenes[i], at, "index");
    s.seed = in.get<std::uint64_t>(scenes[i], at, "seed");
    s.name = in.get<std::string>(scenes[i], at, "name");
    s.objects = in.get<int>(scenes[i], at, "objects");
    s.staticGrasps = in.get<int>(scenes[i], at, "static_grasps");
    // As runBench sets it: from the count, NaN without a complexity primitive.
    s.complexity = s.staticGrasps >= 0 ? sceneComplexity(s.staticGrasps)
                                       : std::numeric_limits<double>::quiet_NaN();
    r.scenes.push_back(std::move(s));
  }
  const Json& runs = in.array(res, "result", "runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    r.runs.push_back(readRun(in, runs[i], fmt::format("result.runs[{}]", i)));
  }
  if (r.runs.size() != r.scenes.size() * r.primitives.size()) {
    in.fail("result.runs", fmt::format("expected {} runs (scenes × primitives), got {}",
                                       r.scenes.size() * r.primitives.size(), r.runs.size()));
  }
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    const BenchRun& run = r.runs[i];
    if (run.scene != r.scenes[i / r.primitives.size()].index ||
        run.primitive != r.primitives[i % r.primitives.size()]) {
      in.fail(fmt::format("result.runs[{}]", i), "runs must be scene-major, primitives in order");
    }
  }
  return part;
}

BenchPart mergeBenchParts(std::vector<BenchPart> parts) {
  if (parts.empty()) throw InvalidArgument("nothing to merge: no bench part given");
  // In shard order, so that the merge does not depend on the order the parts are given in.
  std::sort(parts.begin(), parts.end(), [](const BenchPart& a, const BenchPart& b) {
    return a.result.shard.index < b.result.shard.index;
  });
  const BenchPart& first = parts.front();
  const int shards = first.result.shard.count;
  std::set<int> seen;
  for (const BenchPart& part : parts) {
    if (const std::string why = mismatch(first, part); !why.empty()) {
      throw InvalidArgument(fmt::format("shard {} of {} belongs to another benchmark: {}",
                                        part.result.shard.index + 1, part.result.shard.count, why));
    }
    if (!seen.insert(part.result.shard.index).second) {
      throw InvalidArgument(
          fmt::format("shard {} of {} is given twice", part.result.shard.index + 1, shards));
    }
  }
  for (int k = 0; k < shards; ++k) {
    if (!seen.count(k)) {
      throw InvalidArgument(fmt::format("shard {} of {} is missing", k + 1, shards));
    }
  }

  BenchPart merged;
  merged.summary = first.summary;
  merged.host = first.host;
  merged.summary.totalSeconds = 0.0;
  merged.summary.peakResidentBytes = 0;
  BenchResult& out = merged.result;
  out = first.result;
  out.shard = {};
  out.scenes.clear();
  out.runs.clear();
  out.preparationSeconds = 0.0;
  out.runSeconds = 0.0;
  std::vector<std::string> precomputations;                            // in shard order
  std::vector<std::pair<const BenchScene*, const BenchRun*>> byScene;  // run of each scene
  const std::size_t primitives = out.primitives.size();
  for (const BenchPart& part : parts) {
    merged.summary.totalSeconds += part.summary.totalSeconds;
    merged.summary.peakResidentBytes =
        std::max(merged.summary.peakResidentBytes, part.summary.peakResidentBytes);
    out.preparationSeconds += part.result.preparationSeconds;
    out.runSeconds += part.result.runSeconds;
    precomputations.push_back(
        fmt::format("shard {}: {}", part.result.shard.index + 1, part.summary.precomputation));
    merged.summary.startTime = std::min(merged.summary.startTime, part.summary.startTime);
    for (std::size_t s = 0; s < part.result.scenes.size(); ++s) {
      byScene.emplace_back(&part.result.scenes[s], &part.result.runs[s * primitives]);
    }
  }
  std::sort(byScene.begin(), byScene.end(),
            [](const auto& a, const auto& b) { return a.first->index < b.first->index; });
  if (static_cast<int>(byScene.size()) != out.sceneCount) {
    throw InvalidArgument(fmt::format("the parts hold {} scenes, the benchmark has {}",
                                      byScene.size(), out.sceneCount));
  }
  for (std::size_t i = 0; i < byScene.size(); ++i) {
    if (byScene[i].first->index != static_cast<int>(i)) {
      throw InvalidArgument(fmt::format("scene {} is missing or given twice", i));
    }
    out.scenes.push_back(*byScene[i].first);
    out.runs.insert(out.runs.end(), byScene[i].second, byScene[i].second + primitives);
  }
  merged.summary.precomputation = fmt::format("{}", fmt::join(precomputations, "; "));
  return merged;
}

}  // namespace clutterplan
