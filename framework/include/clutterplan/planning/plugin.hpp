#pragma once
// The plugin registry: action primitives and cross-checkers, registered in the binary itself
// (primitives) or loaded from shared libraries found on a search path. Loading never throws
// and never crashes on a bad library: every problem is collected with the file it concerns.
// docs/plugins.md describes the search order, the ABI check and the messages.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/planning/plan_checker.hpp"

namespace clutterplan {

/// The kind of plugin providing an ActionPrimitive.
inline constexpr std::string_view kPrimitiveKind = "primitive";
/// The kind of plugin providing a PlanChecker.
inline constexpr std::string_view kCheckerKind = "checker";
/// Colon-separated directories (or library files) searched after the command line.
inline constexpr const char* kPluginPathEnvVar = "CLUTTERPLAN_PLUGIN_PATH";
/// Plugin libraries are named `<prefix><name><suffix>`, e.g. clutterplan_clutter_grasp.so.
inline constexpr std::string_view kPluginFilePrefix = "clutterplan_";
/// Suffix of plugin library names (see kPluginFilePrefix).
inline constexpr std::string_view kPluginFileSuffix = ".so";

/// A plugin asked for could not be created (unknown name, create() threw or returned null).
class CLUTTERPLAN_API PluginError : public std::runtime_error {
 public:
  /// An error with the message `what`.
  explicit PluginError(const std::string& what);
  ~PluginError() override;
};

/// What the registry knows about one available plugin.
struct CLUTTERPLAN_API PluginDescriptor {
  std::string kind;  ///< "primitive", "checker", …
  std::string name;  ///< unique within its kind
  std::string description;                ///< one sentence
  std::string frameworkVersion;           ///< the version it was built against
  std::vector<ParameterDecl> parameters;  ///< primitives and checkers: from parameters()
  PrimitiveCapabilities capabilities;     ///< primitives: from capabilities()
  std::filesystem::path file;             ///< the library; empty when built into the binary

  /// Whether it is built into the binary rather than loaded from a library.
  bool builtIn() const { return file.empty(); }
  /// The file, or "built-in".
  std::string origin() const;
};

/// A library that could not be loaded or was ignored. Plugins with problems are not available.
struct CLUTTERPLAN_API PluginProblem {
  std::filesystem::path file;  ///< the library or search-path entry concerned
  std::string pluginName;      ///< from the plugin's entry, else from the file name; may be empty
  std::string message;         ///< a full sentence that starts with the file
};

/// One place to look for plugins: a directory (every `*.so` in it, in name order) or a file.
struct CLUTTERPLAN_API PluginSearchEntry {
  std::filesystem::path path;  ///< the directory or library file
  std::string source;     ///< where the entry came from, for messages: "command line", the env var…
  bool mustExist = true;  ///< a missing entry is a problem (but not the default folder)
};

/// The search path, highest priority first: `commandLine` entries, then each entry of
/// CLUTTERPLAN_PLUGIN_PATH, then pluginDirectoryBeside(the running executable).
CLUTTERPLAN_API std::vector<PluginSearchEntry> pluginSearchPath(
    const std::vector<std::filesystem::path>& commandLine);
/// The same with the environment value and the executable given (nullptr / empty: none).
CLUTTERPLAN_API std::vector<PluginSearchEntry> pluginSearchPath(
    const std::vector<std::filesystem::path>& commandLine, const char* envValue,
    const std::filesystem::path& executable);

/// `<dir of executable>/../lib/clutterplan/plugins` (the install layout, mirrored in the build
/// tree), normalised.
CLUTTERPLAN_API std::filesystem::path pluginDirectoryBeside(
    const std::filesystem::path& executable);
/// The running executable (/proc/self/exe), or empty if unknown.
CLUTTERPLAN_API std::filesystem::path currentExecutable();

/// The available plugins: primitives built into the binary and plugins loaded from libraries,
/// with every problem met while loading.
class CLUTTERPLAN_API PluginRegistry {
 public:
  /// Makes one instance of a built-in primitive.
  using PrimitiveFactory = std::function<std::unique_ptr<ActionPrimitive>()>;

  PluginRegistry();
  ~PluginRegistry();
  /// Takes over the plugins and problems of the registry moved from.
  PluginRegistry(PluginRegistry&&) noexcept;
  /// As above, in place of this registry's own.
  PluginRegistry& operator=(PluginRegistry&&) noexcept;
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// Registers a primitive compiled into the binary; its name, description and parameters come
  /// from one instance. Throws PluginError if the name is taken or the factory fails.
  void addPrimitive(const PrimitiveFactory& factory);
  /// As above, with a factory that default-constructs a `Primitive`.
  template <class Primitive>
  void addPrimitive() {
    addPrimitive([] { return std::make_unique<Primitive>(); });
  }

  /// Loads one plugin library. Returns whether it added a plugin; if not, a problem is recorded.
  /// A name already registered (earlier on the search path, or built in) keeps the first.
  bool loadLibrary(const std::filesystem::path& file);
  /// Loads every entry of a search path, in order. Files and folders seen before are skipped.
  void loadSearchPath(const std::vector<PluginSearchEntry>& searchPath);

  /// Every available plugin, ordered by kind then name.
  std::vector<PluginDescriptor> plugins() const;
  /// The plugin (kind, name), or nullptr.
  const PluginDescriptor* find(std::string_view kind, std::string_view name) const;
  /// Names of the available plugins of one kind, sorted.
  std::vector<std::string> names(std::string_view kind) const;

  /// A new instance of primitive `name`, set up with its declared defaults (setup() again to
  /// plan with other values). The library stays loaded while the instance lives. Throws
  /// PluginError naming the file when the name is unknown or create() or setup() fails.
  std::shared_ptr<ActionPrimitive> createPrimitive(std::string_view name) const;
  /// A new instance of checker `name`; throws like createPrimitive.
  std::shared_ptr<PlanChecker> createChecker(std::string_view name) const;
  /// A new instance of a plugin of any kind as an opaque pointer, destroyed by the plugin's own
  /// destroy(); for kinds this registry has no typed accessor for yet. Throws like createPrimitive.
  std::shared_ptr<void> createRaw(std::string_view kind, std::string_view name) const;

  /// Every load problem, in the order met.
  const std::vector<PluginProblem>& problems() const;
  /// The problems concerning plugin `name`: to explain why a requested plugin is missing.
  std::vector<PluginProblem> problemsFor(std::string_view name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clutterplan
