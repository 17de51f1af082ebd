// clutterplan bench: the paper's Section III experiment on random scenes (docs/benchmarks.md).
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "area_option.hpp"
#include "bench_check.hpp"
#include "bench_scaling.hpp"
#include "bench_task.hpp"
#include "checker_options.hpp"
#include "clutterplan/core/atomic_file.hpp"
#include "clutterplan/core/error.hpp"
#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/version.hpp"
#include "clutterplan/experiments/bench_csv.hpp"
#include "clutterplan/experiments/bench_figures.hpp"
#include "clutterplan/experiments/bench_part.hpp"
#include "clutterplan/experiments/bench_statistics.hpp"
#include "clutterplan/experiments/bench_summary.hpp"
#include "clutterplan/experiments/check_validation.hpp"
#include "clutterplan/experiments/machine_info.hpp"
#include "clutterplan/experiments/ompl_benchmark_log.hpp"
#include "command.hpp"
#include "plugin_options.hpp"
#include "progress_bar.hpp"
#include "push_model_options.hpp"
#include "shard_option.hpp"
#include "threads_option.hpp"
#include "uncertainty_option.hpp"

namespace clutterplan::app {
namespace {

struct BenchCommandOptions {
  int scenes = 100;
  int objects = 6;
  std::string area = "0.4x0.5";
  std::uint64_t seed = 1;
  bool shelf = false;
  std::vector<std::string> primitives = {"clutter_grasp", "push_grasp", "static_grasp"};
  std::string complexityPrimitive = "static_grasp";
  std::size_t mostComplex = 60;
  bool check = false;
  std::shared_ptr<CheckerOptions> checker;  // --checker and tolerances, for --check
  std::shared_ptr<UncertaintyOption> uncertainty;  // --uncertainty and --samples
  int perturb = 0;                                 // --perturb K, with --check
  bool differential = false;                       // --differential
  std::uint64_t perturbSeed = 1;
  std::string out = "bench-results";
  bool noProgress = false;
  int threads = 1;
  std::string shard;               // --shard K/N, empty: every scene
  std::vector<std::string> merge;  // --merge DIR...: the parts to merge instead of running
  ScalingCommandOptions scaling;
  TaskBenchOptions task;
};

// The command as it could be typed again (options in a fixed order), for summary.md and bench.log.
std::string commandLine(const BenchCommandOptions& o) {
  std::string line = fmt::format("clutterplan bench --scenes {} --objects {} --area {} --seed {}",
                                 o.scenes, o.objects, o.area, o.seed);
  if (o.shelf) line += " --shelf";
  line += o.uncertainty->commandLine();
  line += " --primitives " + fmt::format("{}", fmt::join(o.primitives, ","));
  line += fmt::format(" --threads {}", o.threads);
  const BenchCommandOptions defaults;
  if (o.complexityPrimitive != defaults.complexityPrimitive) {
    line += " --complexity-primitive " + o.complexityPrimitive;
  }
  if (o.mostComplex != defaults.mostComplex) line += fmt::format(" --most-complex {}", o.mostComplex);
  if (o.check) {
    const CheckerOptions checkerDefaults;
    line += " --check";
    if (o.checker->checker != checkerDefaults.checker) line += " --checker " + o.checker->checker;
    if (o.checker->tolerance.position != checkerDefaults.tolerance.position) {
      line += fmt::format(" --position-tolerance {}", o.checker->tolerance.position);
    }
    if (o.checker->tolerance.yawDeg != checkerDefaults.tolerance.yawDeg) {
      line += fmt::format(" --yaw-tolerance {}", o.checker->tolerance.yawDeg);
    }
    if (o.perturb > 0)
      line += fmt::format(" --perturb {} --perturb-seed {}", o.perturb, o.perturbSeed);
  }
  if (o.differential) line += " --differential";
  return line;
}

void writeInto(const std::filesystem::path& dir, const std::string& name, const std::string& content) {
  writeFileAtomically(dir / name, content);
  spdlog::info("wrote {}", (dir / name).string());
}

// Every output of a benchmark, and its lines on stdout: the same for a run, a shard and a merge.
void writeBenchOutputs(const std::filesystem::path& dir, const BenchPart& part) {
  const BenchResult& result = part.result;
  const BenchSummaryContext& summary = part.summary;
  BenchLogContext log;
  log.version = summary.version;
  log.host = part.host;
  log.startTime = summary.startTime;
  log.cpuInfo = summary.machine;
  log.setup = summary.command + "\n";
  log.totalSeconds = summary.totalSeconds;

  writeInto(dir, "runs.csv", benchRunsCsv(result));
  writeInto(dir, "summary.md", benchSummaryMarkdown(result, summary));
  writeInto(dir, "bench.log", omplBenchmarkLog(benchOmplExperiment(result, log)));
  writeInto(dir, "grasps_vs_complexity.svg", graspsVsComplexitySvg(result, summary.mostComplex));
  writeInto(dir, "time_to_first.svg", timeToFirstSvg(result, summary.mostComplex));
  if (result.checked) {
    writeInto(dir, "checks.csv", benchChecksCsv(result));
    writeInto(dir, "validation.md", checkValidationMarkdown(result, summary.command));
  }

  std::cout << fmt::format("bench: {} scenes x {} primitives in {:.1f} s ({})\n",
                           result.scenes.size(), result.primitives.size(), summary.totalSeconds,
                           summary.precomputation);
  const auto all = allScenes(result);
  for (std::size_t p = 0; p < result.primitives.size(); ++p) {
    const PrimitiveStats s = primitiveStats(result, p, all);
    std::cout << fmt::format(
        "  {:<14} solves {:>3}/{} scenes, {:.1f} grasps per scene; median "
        "{:.1f} us per evaluation, {:.3f} ms to the first\n",
        s.primitive, s.solved, s.scenes, s.meanGraspsFeasible, s.medianTimePerEvaluationS * 1e6,
        s.medianTimeToFirstS * 1e3);
  }
}

// The name of a shard's part file in its output directory, which --merge reads.
constexpr const char* kPartFile = "bench-part.json";

// A part file's text; throws std::runtime_error when it is not a regular file, is larger than a
// part needs to be (about 800 bytes per run: 100 000 scenes of three primitives in two shards
// are 120 MB each), or cannot be read. The cap bounds the memory the JSON parser takes.
std::string readPartFile(const std::filesystem::path& file) {
  constexpr std::uintmax_t kMaxPartBytes = std::uintmax_t{256} << 20;
  if (!std::filesystem::is_regular_file(file)) {
    throw std::runtime_error(std::filesystem::exists(file) ? "not a regular file" : "no such file");
  }
  if (std::filesystem::file_size(file) > kMaxPartBytes) throw std::runtime_error("over 256 MiB");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw std::runtime_error("read error");
  return text.str();
}

// bench --merge DIR...: every shard's part as the outputs of one run.
int runMergeCommand(const BenchCommandOptions& o) {
  std::vector<BenchPart> parts;
  for (const std::string& given : o.merge) {
    std::filesystem::path file(given);
    if (std::filesystem::is_directory(file)) file /= kPartFile;
    std::string text;
    try {
      text = readPartFile(file);
    } catch (const std::exception& e) {
      spdlog::error("{}: cannot read: {} (a directory bench --shard wrote, or its {})",
                    file.string(), e.what(), kPartFile);
      return toInt(ExitCode::kInvalidInput);
    }
    try {
      parts.push_back(readBenchPart(text, file.string()));
    } catch (const InvalidArgument& e) {
      spdlog::error("{}", e.what());
      return toInt(ExitCode::kInvalidInput);
    }
  }
  BenchPart merged;
  try {
    merged = mergeBenchParts(std::move(parts));
  } catch (const InvalidArgument& e) {
    spdlog::error("cannot merge: {}", e.what());
    return toInt(ExitCode::kInvalidInput);
  }
  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  writeBenchOutputs(dir, merged);
  return toInt(ExitCode::kSuccess);
}

int runBenchCommand(const BenchCommandOptions& o, const PluginOptions& plugins,
                    const PushModelOptions& models) {
  const auto start = std::chrono::steady_clock::now();
  const std::string startTime = utcTimestamp();
  const PluginRegistry registry = loadPluginRegistry(plugins);
  BenchOptions bench;
  for (const auto& name : o.primitives) {
    auto primitive = createGraspPrimitiveReporting(registry, name);
    if (!primitive) return toInt(ExitCode::kUsageError);
    bench.primitives.push_back(std::move(primitive));
  }
  if (!o.complexityPrimitive.empty()) {
    bench.complexityPrimitive = createGraspPrimitiveReporting(registry, o.complexityPrimitive);
    if (!bench.complexityPrimitive) return toInt(ExitCode::kUsageError);
  }
  if (o.check) {
    if (!checkerAvailableReporting(registry, o.checker->checker)) return toInt(ExitCode::kUsageError);
    PerturbationOptions perturbation;
    perturbation.draws = o.perturb;
    perturbation.seed = o.perturbSeed;
    if (o.perturb > 0 && o.uncertainty->sigmas.empty()) {
      spdlog::error(
          "--perturb draws the true poses from the objects' uncertainty: give --uncertainty");
      return toInt(ExitCode::kUsageError);
    }
    auto check = benchCheckFrom(registry, o.checker->checker, o.checker->tolerance, perturbation);
    if (!check) return toInt(ExitCode::kUsageError);
    bench.check = std::move(*check);
  }
  const auto area = parseArea(o.area);
  bench.scenes = o.scenes;
  bench.generator.objects = o.objects;
  bench.generator.areaX = area->first;
  bench.generator.areaY = area->second;
  bench.generator.seed = o.seed;
  bench.generator.shelf = o.shelf;
  o.uncertainty->applyTo(bench.generator);
  bench.threads = o.threads;
  bench.differential = o.differential;
  if (!o.shard.empty()) {
    const Shard shard = *parseShard(o.shard);  // checked by the option
    bench.shard = {shard.index, shard.count};
  }
  auto stats = std::make_shared<PushModelStats>();
  bench.pushModel = makePushModelFactory(models, stats);
  auto bar = std::make_shared<ProgressBar>(ProgressBar::wanted(o.noProgress));
  bar->label("bench");
  bench.progress = [bar](std::size_t done, std::size_t total) { bar->update(done, total); };

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir);
  BenchResult result;
  try {
    result = runBench(bench);
  } catch (const InvalidArgument& e) {
    bar->clear();
    spdlog::error("{}", e.what());
    return toInt(ExitCode::kInvalidInput);
  }
  bar->clear();

  const MachineInfo machine = currentMachine();
  BenchPart part;
  part.result = std::move(result);
  part.host = machine.host;
  BenchSummaryContext& summary = part.summary;
  summary.command = commandLine(o);
  summary.machine = machine.describe();
  summary.startTime = startTime;
  summary.version = std::string(frameworkVersion());
  summary.precomputation = models.noCache ? "none (--no-cache: the engine predicts every push)"
                                          : stats->describe();
  summary.totalSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.peakResidentBytes = peakResidentBytes();
  summary.mostComplex = o.mostComplex;
  if (o.shard.empty()) {
    writeBenchOutputs(dir, part);
  } else {
    // The part file keeps the command without --shard, which every part of one benchmark shares;
    // the shard's own outputs say which part they are.
    writeInto(dir, kPartFile, benchPartJson(part));
    BenchPart shown = part;
    shown.summary.command += " --shard " + o.shard;
    writeBenchOutputs(dir, shown);
  }
  return toInt(ExitCode::kSuccess);
}

}  // namespace

void registerBenchCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "bench", "Run every primitive on random scenes as in the paper's Section III; write "
               "runs.csv, summary.md, bench.log and the paper's Fig. 7 and 8");
  addVersionFlag(*command);
  auto o = std::make_shared<BenchCommandOptions>();
  command->add_option("--scenes", o->scenes, "Number of random scenes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command->add_option("--objects", o->objects, "Objects per scene")->check(CLI::Range(1, 1000))->capture_default_str();
  command->add_option("--area", o->area, "Placement area of the object centres, XxY in metres")
      ->check(checkArea)
      ->capture_default_str();
  command->add_option("--seed", o->seed, "Seed of the first scene (scene i: seed + i)")->capture_default_str();
  command->add_flag("--shelf", o->shelf, "Walls on the left, right and back of the area");
  command->add_option("--primitives", o->primitives, "Primitives to compare, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--complexity-primitive", o->complexityPrimitive,
                      "Primitive whose grasp count defines complexity (the paper: static_grasp)")
      ->capture_default_str();
  command->add_option("--most-complex", o->mostComplex, "Scenes in the figures (the most complex)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command->add_flag("--check", o->check,
                    "Replay every planned grasp with the cross-checker (adds check columns, "
                    "checks.csv and validation.md)");
  o->checker = addCheckerOptions(*command);
  auto* perturb =
      command
          ->add_option("--perturb", o->perturb,
                       "With --check: also replay every plan on K draws of the true poses from the "
                       "scenes' uncertainty (needs --uncertainty; docs/validation.md)")
          ->check(CLI::Range(1, 10000));
  perturb->needs(command->get_option("--check"));
  command->add_option("--perturb-seed", o->perturbSeed, "Seed of the perturbed draws")
      ->needs(perturb)
      ->capture_default_str();
  o->uncertainty = addUncertaintyOption(*command);
  command->add_flag("--differential", o->differential,
                    "Also evaluate every candidate with the engine predicting every push and count "
                    "the verdicts that differ (runs.csv columns and a summary section; slow)");
  command->add_option("--out", o->out, "Output directory")->capture_default_str();
  addShardOption(*command, o->shard,
                 "Run only part K of N of the scenes (scene i when i mod N = K - 1) and write "
                 "bench-part.json beside the outputs, for --merge (docs/benchmarks.md, "
                 "\"Sharding\")");
  command
      ->add_option("--merge", o->merge,
                   "Merge the parts that bench --shard wrote (their directories or "
                   "bench-part.json files) into the outputs of one run, in --out")
      ->expected(1, -1);
  command->add_flag("--no-progress", o->noProgress, "No progress bar on stderr");
  // Default 1, unlike plan's: bench measures time per evaluation, and scenes run side by side
  // would share the cores it measures on.
  addThreadsOption(*command, o->threads,
                   "Scenes evaluated at once, each primitive on one thread (default 1: timings "
                   "without contention)");
  addScalingOptions(*command, o->scaling);
  addTaskBenchOptions(*command, o->task);
  // The scaling study draws its own scenes and plans with one primitive, unchecked: the
  // benchmark's scene, primitive and check options would be silently ignored, so refuse them.
  for (const char* benchOnly :
       {"--scenes", "--objects", "--area", "--shelf", "--primitives", "--complexity-primitive",
        "--most-complex", "--check", "--threads", "--uncertainty", "--samples", "--differential"}) {
    command->get_option("--scaling")->excludes(command->get_option(benchOnly));
    if (std::string(benchOnly) != "--check") {
      command->get_option("--task")->excludes(command->get_option(benchOnly));
    }
  }
  command->get_option("--task")->excludes(command->get_option("--scaling"));
  // A merge runs nothing: every option that says what to run belongs to the shards' commands.
  for (const char* runOnly :
       {"--scenes", "--objects", "--area", "--seed", "--shelf", "--primitives",
        "--complexity-primitive", "--most-complex", "--check", "--threads", "--uncertainty",
        "--samples", "--differential", "--shard", "--scaling", "--task", "--perturb"}) {
    command->get_option("--merge")->excludes(command->get_option(runOnly));
  }
  for (const char* notSharded : {"--scaling", "--task"}) {
    command->get_option("--shard")->excludes(command->get_option(notSharded));
  }
  auto plugins = addPluginOptions(*command);
  auto models = addPushModelOptions(*command);
  command->callback([&action, o, plugins, models] {
    action = [o, plugins, models] {
      if (!o->merge.empty()) return runMergeCommand(*o);
      if (o->task.enabled) {
        return runTaskBenchCommand(o->task, o->seed, o->out, o->noProgress, *plugins, *models,
                                   o->check ? o->checker->checker : std::string(),
                                   o->checker->tolerance);
      }
      if (o->scaling.enabled) {
        ScalingCommandOptions scaling = o->scaling;
        scaling.seed = o->seed;  // --seed: the first scene of every object count
        return runScalingCommand(scaling, o->out, o->noProgress, *plugins, *models);
      }
      return runBenchCommand(*o, *plugins, *models);
    };
  });
}

}  // namespace clutterplan::app
