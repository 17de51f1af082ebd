// Loading plugin libraries: dlopen, the entry symbol, the ABI check, then (for primitives) one
// probe instance to read the declared parameters (primitives and checkers). Every failure becomes a PluginProblem.
#include <dlfcn.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <system_error>
#include <type_traits>
#include <utility>

#include "clutterplan/core/text.hpp"
#include "clutterplan/core/version_config.hpp"
#include "clutterplan/planning/plugin.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace clutterplan {
namespace {

// Closes the library when the last plugin entry or instance using it is gone.
class LibraryHandle {
 public:
  explicit LibraryHandle(void* handle) : handle_(handle) {}
  ~LibraryHandle() { ::dlclose(handle_); }
  LibraryHandle(const LibraryHandle&) = delete;
  LibraryHandle& operator=(const LibraryHandle&) = delete;
  void* get() const { return handle_; }

 private:
  void* handle_;
};

std::string lastDlError() {
  const char* error = ::dlerror();
  return error != nullptr ? error : "unknown error";
}

// clutterplan_<name>.so → <name>: lets a broken library be tied to the plugin a user asked for.
std::string nameFromFile(const std::filesystem::path& file) {
  std::string stem = file.filename().string();
  if (stem.ends_with(kPluginFileSuffix)) stem.resize(stem.size() - kPluginFileSuffix.size());
  if (stem.starts_with(kPluginFilePrefix)) return stem.substr(kPluginFilePrefix.size());
  return stem;
}

// The leading number of "MAJOR.MINOR.PATCH", or nullopt.
std::optional<long> majorOf(const char* version) {
  char* end = nullptr;
  const long major = std::strtol(version, &end, 10);
  if (end == version) return std::nullopt;
  return major;
}

void destroyQuietly(void (*destroy)(void*), void* instance) {
  try {
    destroy(instance);
  } catch (...) {  // a throwing destructor must not take the host down
  }
}

}  // namespace

PluginError::PluginError(const std::string& what) : std::runtime_error(what) {}
PluginError::~PluginError() = default;

std::string PluginDescriptor::origin() const { return builtIn() ? "built-in" : file.string(); }

struct PluginRegistry::Impl {
  struct Entry {
    PluginDescriptor descriptor;
    PrimitiveFactory builtInPrimitive;       // built-in plugins
    std::shared_ptr<LibraryHandle> library;  // loaded plugins
    const ClutterplanPluginInfo* info = nullptr;
  };
  using Key = std::pair<std::string, std::string>;  // (kind, name)

  std::map<Key, Entry> entries;
  std::vector<PluginProblem> problems;
  std::set<std::filesystem::path> seen;  // canonical files and folders already searched

  const Entry& require(std::string_view kind, std::string_view name) const {
    auto it = entries.find(Key(kind, name));
    if (it != entries.end()) return it->second;
    std::string available;
    std::vector<std::string> names;
    for (const auto& [key, entry] : entries) {
      if (key.first != kind) continue;
      available += (available.empty() ? "" : ", ") + key.second;
      names.push_back(key.second);
    }
    std::string why;
    for (const auto& problem : problems) {
      if (problem.pluginName == name) why += "\n  " + problem.message;
    }
    const auto guess = closestMatch(name, names);
    throw PluginError(fmt::format("no {} plugin named '{}' ({}available: {}){}", kind, name,
                                  guess ? fmt::format("did you mean '{}'? ", *guess) : "",
                                  available.empty() ? "none" : available, why));
  }

  // A new instance from a loaded library; the deleter keeps the library loaded.
  static std::shared_ptr<void> createFromLibrary(const Entry& entry) {
    const auto& d = entry.descriptor;
    void* instance = nullptr;
    try {
      instance = entry.info->create();
    } catch (const std::exception& e) {
      throw PluginError(fmt::format("{}: creating {} '{}' failed: {}", d.file.string(), d.kind,
                                    d.name, e.what()));
    } catch (...) {
      throw PluginError(
          fmt::format("{}: creating {} '{}' failed: create() threw a non-standard "
                      "exception",
                      d.file.string(), d.kind, d.name));
    }
    if (instance == nullptr) {
      throw PluginError(fmt::format("{}: creating {} '{}' failed: create() returned null",
                                    d.file.string(), d.kind, d.name));
    }
    return std::shared_ptr<void>(instance, [library = entry.library, destroy = entry.info->destroy](
                                               void* p) { destroyQuietly(destroy, p); });
  }
};

PluginRegistry::PluginRegistry() : impl_(std::make_unique<Impl>()) {}
PluginRegistry::~PluginRegistry() = default;
PluginRegistry::PluginRegistry(PluginRegistry&&) noexcept = default;
PluginRegistry& PluginRegistry::operator=(PluginRegistry&&) noexcept = default;

void PluginRegistry::addPrimitive(const PrimitiveFactory& factory) {
  PluginDescriptor descriptor;
  descriptor.kind = std::string(kPrimitiveKind);
  descriptor.frameworkVersion = CLUTTERPLAN_FRAMEWORK_VERSION;
  try {
    auto probe = factory ? factory() : nullptr;
    if (!probe) throw PluginError("the factory returned null");
    descriptor.name = probe->name();
    descriptor.description = probe->description();
    descriptor.parameters = probe->parameters();
    descriptor.capabilities = probe->capabilities();
    ParameterSet check(descriptor.parameters);  // throws on a bad default or a repeated name
  } catch (const std::exception& e) {
    throw PluginError(fmt::format("built-in primitive '{}': {}", descriptor.name, e.what()));
  }
  if (descriptor.name.empty()) throw PluginError("a built-in primitive has an empty name");
  Impl::Key key(descriptor.kind, descriptor.name);
  if (impl_->entries.contains(key)) {
    throw PluginError(fmt::format("primitive '{}' is registered twice", descriptor.name));
  }
  impl_->entries.emplace(std::move(key),
                         Impl::Entry{std::move(descriptor), factory, nullptr, nullptr});
}

bool PluginRegistry::loadLibrary(const std::filesystem::path& file) {
  const std::string path = file.string();
  std::string pluginName = nameFromFile(file);
  auto fail = [&](const std::string& message) {
    impl_->problems.push_back({file, pluginName, path + ": " + message});
    return false;
  };

  // Code anyone may replace is not run: neither a library every user may write nor one in a
  // folder every user may write (sticky or not: a new file there shadows nothing, but one can
  // be put in place before we look).
  for (const auto& [what, where] :
       {std::pair{"the library", file},
        std::pair{"its folder",
                  file.parent_path().empty() ? std::filesystem::path(".") : file.parent_path()}}) {
    struct stat st {};
    if (::stat(where.c_str(), &st) == 0 && (st.st_mode & S_IWOTH) != 0) {
      return fail(
          fmt::format("not loaded: {} ({}) is writable by every user, so anyone could "
                      "change the code it runs; remove that permission (chmod o-w)",
                      what, where.string()));
    }
  }

  // dlopen searches the library path for a name without a slash; a plugin path is a file.
  std::error_code absoluteError;
  const auto absolute = std::filesystem::absolute(file, absoluteError);
  ::dlerror();
  void* handle = ::dlopen((absoluteError ? file : absolute).c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) return fail("cannot load the library: " + lastDlError());
  auto library = std::make_shared<LibraryHandle>(handle);

  ::dlerror();
  void* symbol = ::dlsym(handle, CLUTTERPLAN_PLUGIN_ENTRY_SYMBOL);
  if (symbol == nullptr) {
    return fail(fmt::format("not a clutterplan plugin: it does not export '{}' ({})",
                            CLUTTERPLAN_PLUGIN_ENTRY_SYMBOL, lastDlError()));
  }
  const ClutterplanPluginInfo* info = nullptr;
  try {
    info = reinterpret_cast<ClutterplanPluginEntry>(symbol)();
  } catch (...) {
    return fail(fmt::format("its entry '{}' threw", CLUTTERPLAN_PLUGIN_ENTRY_SYMBOL));
  }
  if (info == nullptr) {
    return fail(fmt::format("its entry '{}' returned null", CLUTTERPLAN_PLUGIN_ENTRY_SYMBOL));
  }
  // Only abiVersion is known to be where we look; read nothing else before it matches.
  if (info->abiVersion != CLUTTERPLAN_PLUGIN_ABI_VERSION) {
    return fail(fmt::format(
        "plugin ABI version {}, but this clutterplan ({}) loads ABI version {} only; rebuild the "
        "plugin against clutterplan {}",
        info->abiVersion, CLUTTERPLAN_FRAMEWORK_VERSION, CLUTTERPLAN_PLUGIN_ABI_VERSION,
        CLUTTERPLAN_FRAMEWORK_VERSION));
  }

  std::vector<std::string> nullFields;
  if (info->kind == nullptr) nullFields.emplace_back("kind");
  if (info->name == nullptr) nullFields.emplace_back("name");
  if (info->description == nullptr) nullFields.emplace_back("description");
  if (info->frameworkVersion == nullptr) nullFields.emplace_back("frameworkVersion");
  if (info->create == nullptr) nullFields.emplace_back("create");
  if (info->destroy == nullptr) nullFields.emplace_back("destroy");
  if (!nullFields.empty()) {
    return fail(fmt::format("invalid plugin entry: null {}", fmt::join(nullFields, ", ")));
  }
  if (*info->name == '\0') return fail("invalid plugin entry: empty name");
  if (*info->kind == '\0') return fail("invalid plugin entry: empty kind");
  pluginName = info->name;

  const auto pluginMajor = majorOf(info->frameworkVersion);
  if (!pluginMajor || *pluginMajor != CLUTTERPLAN_FRAMEWORK_VERSION_MAJOR) {
    return fail(
        fmt::format("built against clutterplan {}, which is incompatible with this "
                    "clutterplan ({}); rebuild the plugin",
                    info->frameworkVersion, CLUTTERPLAN_FRAMEWORK_VERSION));
  }

  Impl::Key key(info->kind, info->name);
  if (auto it = impl_->entries.find(key); it != impl_->entries.end()) {
    return fail(fmt::format("{} '{}' ignored: already provided by {}", info->kind, info->name,
                            it->second.descriptor.origin()));
  }

  Impl::Entry entry;
  entry.descriptor.kind = info->kind;
  entry.descriptor.name = info->name;
  entry.descriptor.description = info->description;
  entry.descriptor.frameworkVersion = info->frameworkVersion;
  entry.descriptor.file = file;
  entry.library = library;
  entry.info = info;

  // One probe instance of a kind the host knows: proves create() works and gives the declared
  // parameters. It is destroyed before `library` can be released.
  auto probe = [&]<class Base>(const char* what) -> bool {
    try {
      auto instance = std::static_pointer_cast<Base>(Impl::createFromLibrary(entry));
      const std::string probeName = instance->name();
      if (probeName != entry.descriptor.name) {
        return fail(fmt::format("plugin '{}' creates a {} named '{}'; the names must match",
                                entry.descriptor.name, what, probeName));
      }
      entry.descriptor.parameters = instance->parameters();
      if constexpr (std::is_same_v<Base, ActionPrimitive>) {
        entry.descriptor.capabilities = instance->capabilities();
      }
      ParameterSet check(entry.descriptor.parameters);  // throws on a bad default or repeated name
    } catch (const PluginError& e) {
      impl_->problems.push_back({file, pluginName, e.what()});
      return false;
    } catch (const std::exception& e) {
      return fail(fmt::format("{} '{}' is invalid: {}", what, pluginName, e.what()));
    } catch (...) {
      return fail(fmt::format("{} '{}' threw a non-standard exception", what, pluginName));
    }
    return true;
  };
  if (entry.descriptor.kind == kPrimitiveKind && !probe.operator()<ActionPrimitive>("primitive")) {
    return false;
  }
  if (entry.descriptor.kind == kCheckerKind && !probe.operator()<PlanChecker>("checker")) {
    return false;
  }
  impl_->entries.emplace(std::move(key), std::move(entry));
  return true;
}

void PluginRegistry::loadSearchPath(const std::vector<PluginSearchEntry>& searchPath) {
  for (const auto& entry : searchPath) {
    std::error_code error;
    const auto status = std::filesystem::status(entry.path, error);
    if (!std::filesystem::exists(status)) {
      if (entry.mustExist) {
        impl_->problems.push_back({entry.path, "",
                                   fmt::format("{}: plugin path (from {}) does not exist",
                                               entry.path.string(), entry.source)});
      }
      continue;
    }
    const auto canonical = std::filesystem::weakly_canonical(entry.path, error);
    if (!impl_->seen.insert(error ? entry.path : canonical).second) continue;
    if (!std::filesystem::is_directory(status)) {
      loadLibrary(entry.path);
      continue;
    }
    std::vector<std::filesystem::path> files;
    for (const auto& item : std::filesystem::directory_iterator(entry.path, error)) {
      const auto name = item.path().filename().string();
      if (name.ends_with(kPluginFileSuffix) && item.is_regular_file(error)) {
        files.push_back(item.path());
      }
    }
    if (error) {
      impl_->problems.push_back({entry.path, "",
                                 fmt::format("{}: cannot list the plugin folder: {}",
                                             entry.path.string(), error.message())});
    }
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const auto canonicalFile = std::filesystem::weakly_canonical(file, error);
      if (!impl_->seen.insert(error ? file : canonicalFile).second) continue;
      loadLibrary(file);
    }
  }
}

std::vector<PluginDescriptor> PluginRegistry::plugins() const {
  std::vector<PluginDescriptor> out;
  out.reserve(impl_->entries.size());
  for (const auto& [key, entry] : impl_->entries) out.push_back(entry.descriptor);
  return out;
}

const PluginDescriptor* PluginRegistry::find(std::string_view kind, std::string_view name) const {
  auto it = impl_->entries.find(Impl::Key(kind, name));
  return it == impl_->entries.end() ? nullptr : &it->second.descriptor;
}

std::vector<std::string> PluginRegistry::names(std::string_view kind) const {
  std::vector<std::string> out;
  for (const auto& [key, entry] : impl_->entries) {
    if (key.first == kind) out.push_back(key.second);
  }
  return out;
}

std::shared_ptr<ActionPrimitive> PluginRegistry::createPrimitive(std::string_view name) const {
  const auto& entry = impl_->require(kPrimitiveKind, name);
  std::shared_ptr<ActionPrimitive> instance;
  if (entry.builtInPrimitive) {
    instance = entry.builtInPrimitive();
    if (!instance) {
      throw PluginError(fmt::format("built-in primitive '{}': the factory returned null", name));
    }
  } else {
    instance = std::static_pointer_cast<ActionPrimitive>(Impl::createFromLibrary(entry));
  }
  try {
    instance->setup(ParameterSet(instance->parameters()));
  } catch (const std::exception& e) {
    throw PluginError(fmt::format("{}: setting up primitive '{}' with its defaults failed: {}",
                                  entry.descriptor.origin(), name, e.what()));
  }
  return instance;
}

std::shared_ptr<PlanChecker> PluginRegistry::createChecker(std::string_view name) const {
  return std::static_pointer_cast<PlanChecker>(
      Impl::createFromLibrary(impl_->require(kCheckerKind, name)));
}

std::shared_ptr<void> PluginRegistry::createRaw(std::string_view kind,
                                                std::string_view name) const {
  if (kind == kPrimitiveKind) return createPrimitive(name);
  if (kind == kCheckerKind) return createChecker(name);
  return Impl::createFromLibrary(impl_->require(kind, name));
}

const std::vector<PluginProblem>& PluginRegistry::problems() const { return impl_->problems; }

std::vector<PluginProblem> PluginRegistry::problemsFor(std::string_view name) const {
  std::vector<PluginProblem> out;
  for (const auto& problem : impl_->problems) {
    if (problem.pluginName == name) out.push_back(problem);
  }
  return out;
}

}  // namespace clutterplan
