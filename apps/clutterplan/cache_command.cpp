// `clutterplan cache info|clean`: what the push database holds on disk, and removing tables
// nobody used for a while (docs/pushdb.md, "The cache on disk").
#include <fmt/chrono.h>
#include <fmt/format.h>

#include <chrono>
#include <ctime>
#include <iostream>

#include "clutterplan/core/exit_codes.hpp"
#include "clutterplan/core/text.hpp"
#include "clutterplan/pushdb/push_cache_files.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "command.hpp"

namespace clutterplan::app {
namespace {

std::string megabytes(std::uintmax_t bytes) {
  return fmt::format("{:.1f} MB", static_cast<double>(bytes) / 1e6);
}

std::string date(std::chrono::system_clock::time_point t) {
  const std::time_t seconds = std::chrono::system_clock::to_time_t(t);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  return fmt::format("{:%Y-%m-%d %H:%M} UTC", utc);
}

std::filesystem::path cacheDir(const std::string& option) {
  return option.empty() ? defaultPushCacheDir() : std::filesystem::path(option);
}

int info(const std::string& cache) {
  const PushCacheInfo info = inspectPushCache(cacheDir(cache));
  std::cout << fmt::format("push database: {}\n", info.dir.string());
  if (!info.exists) {
    std::cout << "  empty (the folder does not exist yet; planning creates it)\n";
    return toInt(ExitCode::kSuccess);
  }
  std::cout << fmt::format("  {}, {}\n", counted(info.tables, "table"), megabytes(info.bytes));
  if (info.refinedFiles > 0) {
    std::cout << fmt::format("  refined rows beside {}, {}\n", counted(info.refinedFiles, "table"),
                             megabytes(info.refinedBytes));
  }
  if (info.oldestUse) {
    std::cout << fmt::format("  last used: the oldest {}, the newest {}\n", date(*info.oldestUse),
                             date(*info.newestUse));
  }
  if (info.temporaries > 0) {
    std::cout << fmt::format(
        "  {} of unfinished writes (removed by `cache clean` once their "
        "writer has exited)\n",
        counted(info.temporaries, "temporary file"));
  }
  return toInt(ExitCode::kSuccess);
}

int clean(const std::string& cache, double olderThanDays) {
  const auto dir = cacheDir(cache);
  const auto age = std::chrono::seconds(static_cast<long long>(olderThanDays * 86400.0));
  const PushCacheCleaning done = cleanPushCache(dir, age);
  std::cout << fmt::format(
      "push database {}: removed {} ({}){}{}\n", dir.string(), counted(done.removed, "table"),
      megabytes(done.bytes),
      olderThanDays > 0 ? fmt::format(", kept {} used in the last {:g} days",
                                      counted(done.kept, "table"), olderThanDays)
                        : "",
      done.temporaries > 0
          ? fmt::format(", and {}", counted(done.temporaries, "stale temporary file"))
          : "");
  return toInt(ExitCode::kSuccess);
}

}  // namespace

void registerCacheCommand(CLI::App& app, CommandAction& action) {
  auto* command = app.add_subcommand("cache", "Show or clean the push database on disk");
  addVersionFlag(*command);
  command->require_subcommand(1);
  auto cache = std::make_shared<std::string>();
  auto days = std::make_shared<double>(0.0);
  const std::string cacheHelp =
      "Push database directory (default: $CLUTTERPLAN_CACHE_DIR, else "
      "$XDG_CACHE_HOME/clutterplan, else ~/.cache/clutterplan)";
  auto* infoCommand =
      command->add_subcommand("info", "Where the push database is, its tables and size");
  infoCommand->add_option("--cache", *cache, cacheHelp);
  infoCommand->callback([&action, cache] { action = [cache] { return info(*cache); }; });
  auto* cleanCommand = command->add_subcommand(
      "clean",
      "Remove push tables (those unused for --older-than days, else all); they are "
      "rebuilt when next needed");
  cleanCommand->add_option("--cache", *cache, cacheHelp);
  cleanCommand
      ->add_option("--older-than", *days,
                   "Remove only the tables not used for this many days (fractions allowed)")
      ->check(CLI::Range(0.0, 36500.0));
  cleanCommand->callback(
      [&action, cache, days] { action = [cache, days] { return clean(*cache, *days); }; });
}

}  // namespace clutterplan::app
