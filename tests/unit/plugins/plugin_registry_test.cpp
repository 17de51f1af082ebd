// The plugin registry: built-in primitives, and libraries good and broken, loaded from the
// test plugins that tests/CMakeLists.txt builds into CLUTTERPLAN_TEST_PLUGIN_DIR.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "clutterplan/io/scene_loader.hpp"
#include "clutterplan/mechanics/scene_push.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/planning/plugin_abi.hpp"
#include "test_paths.hpp"

namespace clutterplan {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

std::filesystem::path testPlugin(const std::string& name) {
  return std::filesystem::path(CLUTTERPLAN_TEST_PLUGIN_DIR) / ("clutterplan_" + name + ".so");
}

class Stay : public ActionPrimitive {
 public:
  static constexpr PrimitiveInfo kInfo{"stay", "Never moves.", {}};
  explicit Stay(const PrimitiveInfo& info = kInfo) : ActionPrimitive(info) {}
  std::vector<ParameterDecl> parameters() const override {
    return {ParameterDecl::real("margin", 0.005, 0.0, 0.05, "Clearance [m].")};
  }
  ActionOutcome evaluate(const PlanningContext& /*context*/, const ActionCandidate& candidate,
                         const EvaluationRequest& /*request*/) const override {
    ActionOutcome evaluation;
    evaluation.action.candidate = candidate;
    evaluation.reasonCode = "stays";
    evaluation.reason = "it stays";
    return evaluation;
  }
};

// The one problem recorded after loading `file`, which must have failed.
PluginProblem onlyProblemOf(const std::filesystem::path& file) {
  PluginRegistry registry;
  EXPECT_FALSE(registry.loadLibrary(file));
  EXPECT_THAT(registry.plugins(), IsEmpty());
  EXPECT_THAT(registry.problems(), SizeIs(1));
  if (registry.problems().empty()) return {};
  const auto problem = registry.problems().front();
  EXPECT_EQ(problem.file, file);
  EXPECT_THAT(problem.message, ::testing::StartsWith(file.string() + ": "));
  return problem;
}

TEST(PluginRegistry, HoldsBuiltInPrimitives) {
  PluginRegistry registry;
  registry.addPrimitive<Stay>();
  const auto* descriptor = registry.find(kPrimitiveKind, "stay");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_TRUE(descriptor->builtIn());
  EXPECT_EQ(descriptor->origin(), "built-in");
  EXPECT_EQ(descriptor->description, "Never moves.");
  ASSERT_THAT(descriptor->parameters, SizeIs(1));
  EXPECT_EQ(descriptor->parameters[0].name, "margin");
  EXPECT_THAT(registry.names(kPrimitiveKind), ElementsAre("stay"));
  auto primitive = registry.createPrimitive("stay");
  ASSERT_NE(primitive, nullptr);
  EXPECT_EQ(primitive->name(), "stay");
  EXPECT_THROW(registry.addPrimitive<Stay>(), PluginError);
}

TEST(PluginRegistry, UnknownPrimitiveNamesWhatIsAvailable) {
  PluginRegistry registry;
  registry.addPrimitive<Stay>();
  try {
    registry.createPrimitive("jump");
    FAIL() << "expected PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no primitive plugin named 'jump' (available: stay)"));
  }
}

TEST(PluginRegistry, LoadsAGoodPluginFromTheBuildTree) {
  PluginRegistry registry;
  const auto file = testPlugin("reject_all");
  ASSERT_TRUE(registry.loadLibrary(file)) << registry.problems().front().message;
  EXPECT_THAT(registry.problems(), IsEmpty());
  const auto* descriptor = registry.find(kPrimitiveKind, "reject_all");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_EQ(descriptor->file, file);
  EXPECT_EQ(descriptor->origin(), file.string());
  EXPECT_EQ(descriptor->description, "Rejects every candidate (plugin tests).");
  EXPECT_EQ(descriptor->frameworkVersion, CLUTTERPLAN_FRAMEWORK_VERSION);
  ASSERT_THAT(descriptor->parameters, SizeIs(3));
  EXPECT_EQ(descriptor->parameters[0].name, "clearance");
  EXPECT_EQ(descriptor->parameters[0].max, 0.1);
  EXPECT_EQ(descriptor->parameters[1].type, ParameterType::kInt);
}

TEST(PluginRegistry, APluginPrimitiveRejectsCandidatesWithAReason) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.loadLibrary(testPlugin("reject_all")));
  auto primitive = registry.createPrimitive("reject_all");
  const Scene scene = loadSceneFileOrThrow(testing::sourceRoot() / "scenes" / "shelf.yaml");
  PlanningContext context(scene, std::make_shared<DirectPushModel>());
  const auto candidates = primitive->candidates(context);
  ASSERT_FALSE(candidates.empty());
  for (const auto& candidate : candidates) {
    const auto evaluation = primitive->evaluate(context, candidate, {});
    EXPECT_FALSE(evaluation.feasible);
    EXPECT_EQ(evaluation.reasonCode, "rejected_by_test");
    EXPECT_THAT(evaluation.reason, HasSubstr("candidate " + std::to_string(candidate.index)));
  }
}

TEST(PluginRegistry, InstancesOutliveTheRegistryAndKeepTheirLibraryLoaded) {
  std::shared_ptr<ActionPrimitive> primitive;
  std::shared_ptr<void> raw;
  {
    PluginRegistry registry;
    ASSERT_TRUE(registry.loadLibrary(testPlugin("reject_all")));
    primitive = registry.createPrimitive("reject_all");
    raw = registry.createRaw(kPrimitiveKind, "reject_all");
  }
  // The vtable and code live in the library: calling them proves it is still mapped.
  EXPECT_EQ(primitive->name(), "reject_all");
  EXPECT_THAT(primitive->parameters(), SizeIs(3));
  EXPECT_EQ(primitive->description(), "Rejects every candidate (plugin tests).");
  raw.reset();
  primitive.reset();  // destroyed by the plugin's destroy(), then the library is closed
}

TEST(PluginRegistry, RejectsAnAbiMismatchNamingTheFileAndBothVersions) {
  const auto file = testPlugin("abi_mismatch");
  const auto problem = onlyProblemOf(file);
  // The plugin's create and destroy abort: reaching this line proves neither was called.
  EXPECT_THAT(problem.message, AllOf(HasSubstr("plugin ABI version 999"),
                                     HasSubstr("loads ABI version " +
                                               std::to_string(CLUTTERPLAN_PLUGIN_ABI_VERSION)),
                                     HasSubstr("rebuild the plugin")));
  EXPECT_EQ(problem.pluginName, "abi_mismatch");
}

TEST(PluginRegistry, RejectsAPluginWhoseCreateThrows) {
  const auto problem = onlyProblemOf(testPlugin("create_throws"));
  EXPECT_THAT(problem.message, HasSubstr("creating primitive 'create_throws' failed: the test "
                                         "plugin refuses to be created"));
  EXPECT_EQ(problem.pluginName, "create_throws");
}

TEST(PluginRegistry, RejectsAPluginWhoseCreateReturnsNull) {
  const auto problem = onlyProblemOf(testPlugin("create_returns_null"));
  EXPECT_THAT(problem.message, HasSubstr("create() returned null"));
}

TEST(PluginRegistry, RejectsALibraryWithoutTheEntrySymbol) {
  const auto problem = onlyProblemOf(testPlugin("no_entry"));
  EXPECT_THAT(problem.message,
              AllOf(HasSubstr("not a clutterplan plugin: it does not export "
                              "'clutterplan_plugin_info'"),
                    HasSubstr("undefined symbol: clutterplan_plugin_info")));  // dlerror verbatim
  EXPECT_EQ(problem.pluginName, "no_entry");
}

TEST(PluginRegistry, RejectsAFileThatIsNotALibrary) {
  const auto dir = testing::scratchDir("plugins_not_a_library");
  const auto file = dir / "clutterplan_fake.so";
  std::ofstream(file) << "this is not an ELF file, just text that happens to end in .so\n";
  const auto problem = onlyProblemOf(file);
  EXPECT_THAT(problem.message, HasSubstr("cannot load the library: " + file.string()));
  EXPECT_EQ(problem.pluginName, "fake");
}

TEST(PluginRegistry, RejectsNullFieldsNamingThem) {
  const auto problem = onlyProblemOf(testPlugin("null_fields"));
  EXPECT_THAT(problem.message, HasSubstr("invalid plugin entry: null name, destroy"));
}

TEST(PluginRegistry, RejectsAPrimitiveWhoseNameDiffersFromItsEntry) {
  const auto problem = onlyProblemOf(testPlugin("wrong_name"));
  EXPECT_THAT(problem.message, HasSubstr("plugin 'wrong_name' creates a primitive named "
                                         "'not_wrong_name'"));
}

TEST(PluginRegistry, RejectsAPluginBuiltAgainstAnotherMajorVersion) {
  const auto problem = onlyProblemOf(testPlugin("future_framework"));
  EXPECT_THAT(problem.message, HasSubstr("built against clutterplan 99.0.0"));
}

TEST(PluginRegistry, KeepsTheFirstOfTwoPluginsWithTheSameName) {
  PluginRegistry registry;
  const auto first = testPlugin("reject_all");
  const auto second = testPlugin("duplicate_reject_all");
  ASSERT_TRUE(registry.loadLibrary(first));
  EXPECT_FALSE(registry.loadLibrary(second));
  EXPECT_EQ(registry.find(kPrimitiveKind, "reject_all")->file, first);
  ASSERT_THAT(registry.problems(), SizeIs(1));
  EXPECT_EQ(
      registry.problems()[0].message,
      second.string() + ": primitive 'reject_all' ignored: already provided by " + first.string());
  EXPECT_THAT(registry.problemsFor("reject_all"), SizeIs(1));
}

TEST(PluginRegistry, ALibraryCannotShadowABuiltIn) {
  PluginRegistry registry;
  registry.addPrimitive([] {
    struct Named final : Stay {
      Named() : Stay({"reject_all", "Never moves.", {}}) {}
    };
    return std::make_unique<Named>();
  });
  EXPECT_FALSE(registry.loadLibrary(testPlugin("reject_all")));
  EXPECT_TRUE(registry.find(kPrimitiveKind, "reject_all")->builtIn());
  EXPECT_THAT(registry.problems()[0].message, HasSubstr("already provided by built-in"));
}

TEST(PluginRegistry, KeepsPluginsOfKindsItHasNoInterfaceFor) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.loadLibrary(testPlugin("other_kind")));
  const auto* descriptor = registry.find("viewer", "other_kind");
  ASSERT_NE(descriptor, nullptr);
  EXPECT_THAT(descriptor->parameters, IsEmpty());
  EXPECT_EQ(registry.find(kPrimitiveKind, "other_kind"), nullptr);
  EXPECT_EQ(registry.find(kCheckerKind, "other_kind"), nullptr);
  auto instance = registry.createRaw("viewer", "other_kind");
  EXPECT_NE(instance, nullptr);
  EXPECT_THROW(registry.createPrimitive("other_kind"), PluginError);
  EXPECT_THROW(registry.createChecker("other_kind"), PluginError);
}

TEST(PluginRegistry, AFolderOfBrokenPluginsGivesOneProblemEachAndNoCrash) {
  PluginRegistry registry;
  registry.loadSearchPath({{CLUTTERPLAN_TEST_PLUGIN_DIR, "test", true}});
  // Name order: clutterplan_duplicate_reject_all.so comes first and takes the name reject_all.
  EXPECT_THAT(registry.names(kPrimitiveKind), ElementsAre("reject_all"));
  EXPECT_THAT(registry.names("viewer"), ElementsAre("other_kind"));
  EXPECT_EQ(registry.find(kPrimitiveKind, "reject_all")->file, testPlugin("duplicate_reject_all"));
  std::vector<std::string> files;
  for (const auto& problem : registry.problems()) files.push_back(problem.file.filename().string());
  EXPECT_THAT(files, ::testing::UnorderedElementsAre(
                         "clutterplan_abi_mismatch.so", "clutterplan_create_returns_null.so",
                         "clutterplan_create_throws.so", "clutterplan_future_framework.so",
                         "clutterplan_no_entry.so", "clutterplan_null_fields.so",
                         "clutterplan_reject_all.so", "clutterplan_wrong_name.so"));
}

TEST(PluginRegistry, SearchesEachFolderAndFileOnce) {
  PluginRegistry registry;
  const std::filesystem::path dir = CLUTTERPLAN_TEST_PLUGIN_DIR;
  registry.loadSearchPath({{testPlugin("reject_all"), "a", true},
                           {dir / "." / "clutterplan_reject_all.so", "b", true}});
  EXPECT_THAT(registry.problems(), IsEmpty());
  EXPECT_THAT(registry.names(kPrimitiveKind), ElementsAre("reject_all"));
}

TEST(PluginRegistry, AMissingSearchPathEntryIsAProblemUnlessOptional) {
  PluginRegistry registry;
  registry.loadSearchPath({{"/nonexistent/plugins", "the command line", true},
                           {"/nonexistent/default", "the install prefix", false}});
  ASSERT_THAT(registry.problems(), SizeIs(1));
  EXPECT_EQ(registry.problems()[0].message,
            "/nonexistent/plugins: plugin path (from the command line) does not exist");
}

TEST(PluginRegistry, CodeEveryUserMayChangeIsNotLoaded) {
  namespace fs = std::filesystem;
  const auto dir = testing::scratchDir("world_writable_plugins");
  const auto copy = dir / "clutterplan_reject_all.so";
  fs::copy_file(testPlugin("reject_all"), copy, fs::copy_options::overwrite_existing);
  auto problemOf = [&] {
    PluginRegistry registry;
    EXPECT_FALSE(registry.loadLibrary(copy));
    EXPECT_EQ(registry.find(kPrimitiveKind, "reject_all"), nullptr);
    return registry.problems().empty() ? std::string() : registry.problems().back().message;
  };
  fs::permissions(copy, fs::perms::others_write, fs::perm_options::add);
  EXPECT_THAT(problemOf(), HasSubstr("not loaded: the library (" + copy.string() +
                                     ") is writable by every user"));
  fs::permissions(copy, fs::perms::others_write, fs::perm_options::remove);
  fs::permissions(dir, fs::perms::others_write, fs::perm_options::add);
  EXPECT_THAT(problemOf(),
              HasSubstr("not loaded: its folder (" + dir.string() + ") is writable by every user"));
  fs::permissions(dir, fs::perms::others_write, fs::perm_options::remove);
  PluginRegistry registry;
  EXPECT_TRUE(registry.loadLibrary(copy));
}

TEST(PluginSearchPath, CommandLineThenEnvironmentThenInstallPrefix) {
  const auto path =
      pluginSearchPath({"/cli/a", "/cli/b"}, "/env/a::/env/b:", "/opt/clutterplan/bin/clutterplan");
  std::vector<std::string> paths;
  for (const auto& entry : path) paths.push_back(entry.path.string());
  EXPECT_THAT(paths, ElementsAre("/cli/a", "/cli/b", "/env/a", "/env/b",
                                 "/opt/clutterplan/lib/clutterplan/plugins"));
  EXPECT_EQ(path[2].source, "CLUTTERPLAN_PLUGIN_PATH");
  EXPECT_TRUE(path[3].mustExist);
  EXPECT_FALSE(path[4].mustExist);
}

TEST(PluginSearchPath, WithoutEnvironmentOrExecutable) {
  const auto path = pluginSearchPath({}, nullptr, {});
  EXPECT_THAT(path, IsEmpty());
}

TEST(PluginSearchPath, TheBuildTreeMirrorsTheInstallLayout) {
  EXPECT_EQ(pluginDirectoryBeside(currentExecutable()),
            testing::binaryDir() / "lib" / "clutterplan" / "plugins");
}

}  // namespace
}  // namespace clutterplan
