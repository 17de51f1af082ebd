// clutterplan precompute SCENE: builds (or reuses) the push tables a scene needs.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/text.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "command.hpp"
#include "progress_bar.hpp"
#include "scene_input.hpp"
#include "threads_option.hpp"

namespace clutterplan::app {
namespace {

std::string describe(const SceneObject& object) {
  const Shape& s = object.shape;
  if (const Box* box = s.asBox()) {
    return fmt::format("box {:g}x{:g} mm", box->size().x() * 1e3, box->size().y() * 1e3);
  }
  if (const Circle* circle = s.asCircle())
    return fmt::format("circle r {:g} mm", circle->radius() * 1e3);
  return fmt::format("polygon, {} vertices", s.asPolygon()->size());
}

}  // namespace

void registerPrecomputeCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand(
      "precompute", "Build the push tables a scene needs (every object x pressure distribution)");
  addVersionFlag(*command);
  struct Options {
    std::string scene;
    std::string cache;
    int threads = allHardwareThreads();
    bool noProgress = false;
  };
  auto options = std::make_shared<Options>();
  command->add_option("SCENE", options->scene, "Scene file (YAML)")->required();
  command->add_option("--cache", options->cache,
                      "Cache directory (default: $CLUTTERPLAN_CACHE_DIR, else "
                      "$XDG_CACHE_HOME/clutterplan, else ~/.cache/clutterplan)");
  addThreadsOption(*command, options->threads,
                   "Worker threads for the simulation (default: every hardware thread)");
  command->add_flag("--no-progress", options->noProgress, "No progress bar on stderr");
  command->callback([&action, options] {
    action = [options] {
      auto scene = loadSceneReporting(options->scene);
      if (!scene) return toInt(ExitCode::kInvalidInput);
      const std::filesystem::path dir =
          options->cache.empty() ? defaultPushCacheDir() : std::filesystem::path(options->cache);
      auto bar = std::make_shared<ProgressBar>(ProgressBar::wanted(options->noProgress));
      PushBuildOptions build;
      build.threads = options->threads;
      build.progress = [bar](std::size_t done, std::size_t total) { bar->update(done, total); };
      PushDatabase database(dir, PushGridSpec{}, build);

      const auto start = std::chrono::steady_clock::now();
      int built = 0;
      int reused = 0;
      double bytes = 0.0;
      std::cout << fmt::format("precompute '{}': cache {}\n", scene->name, dir.string());
      for (const SceneObject& object : scene->objects) {
        for (PressureDistribution pressure : scene->physics.pressure) {
          const double mu = scene->frictionFor(object);
          bar->label(fmt::format("{} / {}", object.name, toString(pressure)));
          const PushCacheEntry e = database.entry(scene->hand, object.shape, pressure, mu);
          bar->clear();
          if (!e.table) {
            spdlog::error("{}: {}", object.name, e.diagnostic);
            return toInt(ExitCode::kInternalError);
          }
          const bool fresh =
              e.outcome == PushCacheOutcome::kBuilt || e.outcome == PushCacheOutcome::kRebuilt;
          (fresh ? built : reused) += 1;
          bytes += static_cast<double>(e.table->bytes().size());
          std::cout << fmt::format(
              "  {:<8} {} ({}), {}, mu {:g}: {} rows in contact, {:.2f} MB, {:.2f} s{}\n",
              toString(e.outcome), object.name, describe(object), toString(pressure), mu,
              e.table->rowsInContact(), e.table->bytes().size() / 1e6, e.seconds,
              e.file.empty() ? "" : " -> " + e.file.filename().string());
        }
      }
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << fmt::format("precompute: {} ({} built, {} reused), {:.1f} MB, {:.2f} s, {}\n",
                               counted(built + reused, "table"), built, reused, bytes / 1e6,
                               seconds, counted(options->threads, "thread"));
      return toInt(ExitCode::kSuccess);
    };
  });
}

}  // namespace clutterplan::app
