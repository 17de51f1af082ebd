// `clutterplan plugins` as a user runs it: the search path, the listing and the warnings.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

using RunResult = testing::CommandResult;

// Runs `app arguments` with CLUTTERPLAN_PLUGIN_PATH unset unless `env` sets it.
RunResult run(const std::filesystem::path& app, const std::string& arguments,
              const std::string& env = "", bool withStderr = true) {
  const std::string command = "env -u CLUTTERPLAN_PLUGIN_PATH " + env + " " + app.string() + " " +
                              arguments + (withStderr ? " 2>&1" : " 2>/dev/null");
  return testing::runShell(command);
}

std::filesystem::path app() { return testing::binaryDir() / "bin" / "clutterplan"; }
std::filesystem::path testPluginDir() { return CLUTTERPLAN_TEST_PLUGIN_DIR; }
std::filesystem::path testPlugin(const std::string& name) {
  return testPluginDir() / ("clutterplan_" + name + ".so");
}

TEST(PluginsCli, ListsAPluginWithItsParameters) {
  const auto r = run(app(), "plugins --plugin-path " + testPlugin("reject_all").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("primitive reject_all: Rejects every candidate (plugin tests).\n"
                                  "  file: " +
                                  testPlugin("reject_all").string()));
  EXPECT_THAT(r.output, HasSubstr("  capabilities: acts on the target; may move nothing; ends with "
                                  "the target grasped\n"));
  EXPECT_THAT(r.output, HasSubstr("    clearance: number, default 0.01, range [0, 0.1]: Extra "
                                  "clearance [m].\n"));
  EXPECT_THAT(r.output, HasSubstr("    attempts: integer, default 3, range >= 1: Tries per "
                                  "candidate.\n"));
  EXPECT_THAT(r.output,
              HasSubstr("searched: " + testPlugin("reject_all").string() + " (the command line)"));
  EXPECT_THAT(r.output, Not(HasSubstr("warning")));
}

TEST(PluginsCli, JsonListsPluginsProblemsAndTheSearchPath) {
  const auto r = run(app(),
                     "plugins --json --plugin-path " + testPlugin("reject_all").string() +
                         " --plugin-path " + testPlugin("abi_mismatch").string(),
                     "", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  ASSERT_TRUE(json["plugins"].is_array());
  bool found = false;
  for (const auto& plugin : json["plugins"]) {
    if (plugin["name"] != "reject_all") continue;
    found = true;
    EXPECT_EQ(plugin["kind"], "primitive");
    EXPECT_EQ(plugin["built_in"], false);
    EXPECT_EQ(plugin["file"], testPlugin("reject_all").string());
    ASSERT_EQ(plugin["parameters"].size(), 3u) << r.output;
    EXPECT_EQ(plugin["parameters"][0]["name"], "clearance");
    EXPECT_EQ(plugin["parameters"][0]["default"], 0.01);
    EXPECT_EQ(plugin["parameters"][0]["max"], 0.1);
    EXPECT_EQ(plugin["parameters"][1]["max"], nullptr);
    EXPECT_EQ(plugin["parameters"][2]["default"], false);
    EXPECT_EQ(plugin["capabilities"], nlohmann::json({{"acts_on", "target"},
                                                      {"moves_target", false},
                                                      {"moves_others", false},
                                                      {"grasps_target", true},
                                                      {"places_object", false}}));
  }
  EXPECT_TRUE(found) << r.output;
  ASSERT_EQ(json["problems"].size(), 1u) << r.output;
  EXPECT_EQ(json["problems"][0]["file"], testPlugin("abi_mismatch").string());
  EXPECT_EQ(json["problems"][0]["plugin"], "abi_mismatch");
  EXPECT_EQ(json["search_path"][0]["path"], testPlugin("reject_all").string());
  EXPECT_EQ(json["search_path"][0]["source"], "the command line");
}

TEST(PluginsCli, BrokenPluginsAreWarningsNamingTheFileAndTheCommandSucceeds) {
  const auto r = run(app(), "plugins --plugin-path " + testPluginDir().string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: " + testPlugin("abi_mismatch").string() +
                                  ": plugin ABI version 999"));
  EXPECT_THAT(r.output, HasSubstr("warning: " + testPlugin("create_throws").string() +
                                  ": creating primitive 'create_throws' failed"));
  EXPECT_THAT(r.output, HasSubstr("warning: " + testPlugin("no_entry").string() +
                                  ": not a clutterplan plugin"));
}

TEST(PluginsCli, AMissingPluginPathIsAWarning) {
  const auto r = run(app(), "plugins --plugin-path /nonexistent/plugins");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("warning: /nonexistent/plugins: plugin path (from the command "
                                  "line) does not exist"));
}

TEST(PluginsCli, FindsPluginsOnTheEnvironmentPathAfterTheCommandLine) {
  // The same plugin name in two folders: the command line wins over CLUTTERPLAN_PLUGIN_PATH.
  const auto dir = testing::scratchDir("plugins_env");
  std::filesystem::create_directories(dir / "cli");
  std::filesystem::create_directories(dir / "env");
  std::filesystem::copy_file(testPlugin("reject_all"), dir / "cli" / "clutterplan_reject_all.so");
  std::filesystem::copy_file(testPlugin("reject_all"), dir / "env" / "clutterplan_reject_all.so");
  const std::string env = "CLUTTERPLAN_PLUGIN_PATH=" + (dir / "env").string();

  const auto onlyEnv = run(app(), "plugins", env);
  EXPECT_EQ(onlyEnv.exitCode, 0) << onlyEnv.output;
  EXPECT_THAT(onlyEnv.output, HasSubstr("  file: " + (dir / "env").string()));

  const auto both = run(app(), "plugins --plugin-path " + (dir / "cli").string(), env);
  EXPECT_EQ(both.exitCode, 0) << both.output;
  EXPECT_THAT(both.output, HasSubstr("  file: " + (dir / "cli").string()));
  EXPECT_THAT(both.output, HasSubstr("warning: " + (dir / "env").string() +
                                     "/clutterplan_reject_all.so: primitive 'reject_all' ignored: "
                                     "already provided by " +
                                     (dir / "cli").string()));
}

TEST(PluginsCli, AnAppFindsThePluginsInstalledBesideItWithoutAnyOption) {
  // A prefix layout of its own: <dir>/bin/clutterplan and <dir>/lib/clutterplan/plugins/.
  const auto dir = testing::scratchDir("plugins_beside");
  std::filesystem::create_directories(dir / "bin");
  std::filesystem::create_directories(dir / "lib" / "clutterplan" / "plugins");
  std::error_code error;
  std::filesystem::create_hard_link(app(), dir / "bin" / "clutterplan", error);
  if (error) std::filesystem::copy_file(app(), dir / "bin" / "clutterplan");
  const auto plugin = dir / "lib" / "clutterplan" / "plugins" / "clutterplan_reject_all.so";
  std::filesystem::copy_file(testPlugin("reject_all"), plugin);

  const auto r = run(dir / "bin" / "clutterplan", "plugins");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, HasSubstr("primitive reject_all: "));
  EXPECT_THAT(r.output, HasSubstr("  file: " + plugin.string()));
  EXPECT_THAT(r.output,
              HasSubstr("searched: " + plugin.parent_path().string() + " (the install prefix)"));
}

TEST(PluginsCli, TheAppInTheBuildTreeFindsThePluginsBuiltBesideIt) {
  const auto r = run(app(), "plugins --json", "", false);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  const auto pluginDir = testing::binaryDir() / "lib" / "clutterplan" / "plugins";
  EXPECT_EQ(json["search_path"].back()["path"], pluginDir.string());
  // Every library built from plugins/ is listed (there may be none yet).
  std::error_code error;
  for (const auto& item : std::filesystem::directory_iterator(pluginDir, error)) {
    if (item.path().extension() != ".so") continue;
    bool listed = false;
    for (const auto& plugin : json["plugins"])
      listed = listed || plugin["file"] == item.path().string();
    EXPECT_TRUE(listed) << item.path() << " is not listed:\n" << r.output;
  }
  EXPECT_EQ(json["problems"].size(), 0u) << r.output;
  // The grasp primitives declare what they may move.
  for (const auto& plugin : json["plugins"]) {
    if (plugin["name"] == "clutter_grasp") {
      EXPECT_EQ(plugin["capabilities"]["moves_others"], true);
      EXPECT_EQ(plugin["capabilities"]["moves_target"], true);
    }
    if (plugin["name"] == "static_grasp") EXPECT_EQ(plugin["capabilities"]["moves_target"], false);
    if (plugin["name"] == "push") {
      EXPECT_EQ(plugin["capabilities"]["acts_on"], "other_object");
      EXPECT_EQ(plugin["capabilities"]["grasps_target"], false);
    }
    if (plugin["kind"] == "checker") EXPECT_FALSE(plugin.contains("capabilities"));
  }
}

}  // namespace
}  // namespace clutterplan
