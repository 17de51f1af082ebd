#pragma once
// The C entry point every plugin exports. The host dlopens the library, looks up
// `clutterplan_plugin_info`, calls it, checks `abiVersion` before reading or calling anything
// else, then calls `create`. No std:: types cross this boundary; the objects created are
// framework types (ActionPrimitive, …) whose type information lives in libclutterplan.
//
// Frozen across ABI versions, so that any host can reject any plugin cleanly: the symbol name,
// the entry's signature (no arguments, returns a pointer to a static struct) and `abiVersion`
// as the struct's first member. Everything after it may change with CLUTTERPLAN_PLUGIN_ABI_VERSION.
#include <cstdint>
#include <type_traits>

#include "clutterplan/core/version_config.hpp"

#define CLUTTERPLAN_PLUGIN_ABI_VERSION 11u
#define CLUTTERPLAN_PLUGIN_ENTRY_SYMBOL "clutterplan_plugin_info"
#define CLUTTERPLAN_PLUGIN_KIND_PRIMITIVE "primitive"
#define CLUTTERPLAN_PLUGIN_KIND_CHECKER "checker"

extern "C" {

/// What a plugin's entry point returns: which plugin it is, and how to create and destroy its
/// instances.
struct ClutterplanPluginInfo {
  std::uint32_t abiVersion;      ///< CLUTTERPLAN_PLUGIN_ABI_VERSION the plugin was built with
  const char* kind;              ///< "primitive" (an ActionPrimitive) or "checker" (a PlanChecker)
  const char* name;              ///< unique name, e.g. "clutter_grasp"
  const char* description;       ///< one sentence
  const char* frameworkVersion;  ///< framework version the plugin was built against
  void* (*create)();             ///< a new instance, owned by the host; may throw
  void (*destroy)(void*);        ///< destroys an instance made by create
};

typedef const ClutterplanPluginInfo* (*ClutterplanPluginEntry)();
}

// Shared body of the plugin-defining macros below.
#define CLUTTERPLAN_DEFINE_PLUGIN_ENTRY_(Base, Class, kindName, pluginName, pluginDescription) \
  static_assert(std::is_base_of_v<Base, Class>,                                                \
                "clutterplan plugin: " #Class " must derive from " #Base);                     \
  static_assert(std::is_default_constructible_v<Class>,                                        \
                "clutterplan plugin: " #Class " must be default constructible");               \
  extern "C" __attribute__((visibility("default"))) const ClutterplanPluginInfo*               \
  clutterplan_plugin_info() {                                                                  \
    static const ClutterplanPluginInfo info = {                                                \
        CLUTTERPLAN_PLUGIN_ABI_VERSION,                                                        \
        kindName,                                                                              \
        pluginName,                                                                            \
        pluginDescription,                                                                     \
        CLUTTERPLAN_FRAMEWORK_VERSION,                                                         \
        []() -> void* { return static_cast<Base*>(new Class()); },                             \
        [](void* p) { delete static_cast<Base*>(p); }};                                        \
    return &info;                                                                              \
  }

/// Defines the entry point of a plugin providing one action primitive `Class`: default
/// constructible, derived from clutterplan::ActionPrimitive, with a `static constexpr
/// clutterplan::PrimitiveInfo kInfo` member (name, description, capabilities) that its constructor
/// passes on, so they are written once. Use once per plugin library, at namespace scope.
#define CLUTTERPLAN_PRIMITIVE_PLUGIN(Class)                                              \
  CLUTTERPLAN_DEFINE_PLUGIN_ENTRY_(::clutterplan::ActionPrimitive, Class,                \
                                   CLUTTERPLAN_PLUGIN_KIND_PRIMITIVE, Class::kInfo.name, \
                                   Class::kInfo.description)

/// Defines the entry point of a plugin providing one cross-checker `Class` (default
/// constructible, derived from clutterplan::PlanChecker, whose name() returns `pluginName`).
#define CLUTTERPLAN_CHECKER_PLUGIN(Class, pluginName, pluginDescription) \
  CLUTTERPLAN_DEFINE_PLUGIN_ENTRY_(::clutterplan::PlanChecker, Class,    \
                                   CLUTTERPLAN_PLUGIN_KIND_CHECKER, pluginName, pluginDescription)
