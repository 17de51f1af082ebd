#include "bench_scaling.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <filesystem>
#include <iostream>

#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/experiments/scaling_study.hpp"
#include "progress_bar.hpp"

namespace clutterplan::app {

void addScalingOptions(CLI::App& command, ScalingCommandOptions& options) {
  command.add_flag("--scaling", options.enabled,
                   "Instead of the benchmark: time per evaluation over objects x uncertainty samples");
  command.add_option("--scaling-objects", options.objects, "Object counts of the scaling study")
      ->delimiter(',')
      ->capture_default_str();
  command.add_option("--scaling-samples", options.samples, "Uncertainty sample counts of the scaling study")
      ->delimiter(',')
      ->capture_default_str();
  command.add_option("--scaling-scenes", options.scenes, "Scenes per object count")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  command.add_option("--scaling-primitive", options.primitive, "Primitive of the scaling study")
      ->capture_default_str();
}

int runScalingCommand(const ScalingCommandOptions& o, const std::string& out, bool noProgress,
                      const PluginOptions& plugins, const PushModelOptions& models) {
  const PluginRegistry registry = loadPluginRegistry(plugins);
  ScalingOptions study;
  study.primitive = createGraspPrimitiveReporting(registry, o.primitive);
  if (!study.primitive) return toInt(ExitCode::kUsageError);
  study.objects = o.objects;
  study.samples = o.samples;
  study.scenesPerCell = o.scenes;
  study.seed = o.seed;
  auto stats = std::make_shared<PushModelStats>();
  study.pushModel = makePushModelFactory(models, stats);
  auto bar = std::make_shared<ProgressBar>(ProgressBar::wanted(noProgress));
  bar->label("scaling");
  study.progress = [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
  ScalingResult result;
  try {
    result = runScalingStudy(study);
  } catch (const InvalidArgument& e) {
    bar->clear();
    spdlog::error("{}", e.what());
    return toInt(ExitCode::kInvalidInput);
  }
  bar->clear();
  std::string command = fmt::format(
      "clutterplan bench --scaling --scaling-objects {} --scaling-samples {} --scaling-scenes {} "
      "--scaling-primitive {}",
      fmt::join(o.objects, ","), fmt::join(o.samples, ","), o.scenes, o.primitive);
  if (o.seed != ScalingCommandOptions{}.seed) command += fmt::format(" --seed {}", o.seed);
  const std::filesystem::path dir(out);
  std::filesystem::create_directories(dir);
  for (const auto& [name, content] :
       {std::pair<const char*, std::string>{"scaling.csv", scalingCsv(result)},
        {"scaling.md", scalingMarkdown(result, command)},
        {"scaling.svg", scalingSvg(result)}}) {
    writeFileAtomically(dir / name, content);
    spdlog::info("wrote {}", (dir / name).string());
  }
  std::cout << fmt::format("scaling: {} cells in {:.1f} s ({})\n", result.cells.size(), result.seconds,
                           stats->describe());
  for (const auto& c : result.cells) {
    std::cout << fmt::format("  {:>3} objects, {:>2} samples: {:9.1f} us per evaluation\n", c.objects,
                             c.samples, c.medianTimePerEvaluationS * 1e6);
  }
  return toInt(ExitCode::kSuccess);
}

}  // namespace clutterplan::app
