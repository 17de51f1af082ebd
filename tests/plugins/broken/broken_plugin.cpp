// Broken plugins for the loader tests, one per BROKEN_* definition (tests/CMakeLists.txt). Each
// must be rejected with a clear message naming its file, and none may crash the host.
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "clutterplan/planning/action_primitive.hpp"
#include "clutterplan/planning/plugin_abi.hpp"

namespace {

using namespace clutterplan;

class Named final : public ActionPrimitive {
 public:
#if defined(BROKEN_WRONG_NAME)
  static constexpr PrimitiveInfo kInfo{"not_wrong_name", "A broken test plugin.", {}};
#else
  static constexpr PrimitiveInfo kInfo{"reject_all", "A broken test plugin.", {}};
#endif
  Named() : ActionPrimitive(kInfo) {}
  ActionOutcome evaluate(const PlanningContext& /*context*/, const ActionCandidate& candidate,
                         const EvaluationRequest& /*request*/) const override {
    ActionOutcome evaluation;
    evaluation.action.candidate = candidate;
    evaluation.reasonCode = "rejected_by_test";
    evaluation.reason = "broken test plugin";
    return evaluation;
  }
};

[[maybe_unused]] void* createNamed() { return static_cast<ActionPrimitive*>(new Named()); }
[[maybe_unused]] void destroyNamed(void* p) { delete static_cast<ActionPrimitive*>(p); }
// The host must not call anything of a plugin whose ABI version does not match.
[[maybe_unused, noreturn]] void* createAborts() { std::abort(); }
[[maybe_unused, noreturn]] void destroyAborts(void* /*p*/) { std::abort(); }
[[maybe_unused]] void* createThrows() {
  throw std::runtime_error("the test plugin refuses to be created");
}
[[maybe_unused]] void* createNull() { return nullptr; }

#if defined(BROKEN_ABI_MISMATCH)
const ClutterplanPluginInfo kInfo = {
    999u,    "primitive",  "abi_mismatch", "Built for another ABI.",
    "0.1.0", createAborts, destroyAborts};
#elif defined(BROKEN_CREATE_THROWS)
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "primitive",  "create_throws", "create() throws.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createThrows, destroyNamed};
#elif defined(BROKEN_CREATE_RETURNS_NULL)
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "primitive", "create_returns_null", "create() returns null.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createNull,  destroyNamed};
#elif defined(BROKEN_NULL_FIELDS)
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "primitive", nullptr, "Has no name.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createNamed, nullptr};
#elif defined(BROKEN_WRONG_NAME)
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "primitive", "wrong_name", "Its primitive has another name.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createNamed, destroyNamed};
#elif defined(BROKEN_DUPLICATE_REJECT_ALL)
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "primitive", "reject_all", "A second plugin named reject_all.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createNamed, destroyNamed};
#elif defined(BROKEN_FUTURE_FRAMEWORK)
const ClutterplanPluginInfo kInfo = {CLUTTERPLAN_PLUGIN_ABI_VERSION,
                                     "primitive",
                                     "future_framework",
                                     "Built against clutterplan 99.",
                                     "99.0.0",
                                     createNamed,
                                     destroyNamed};
#elif defined(BROKEN_OTHER_KIND)
// Not broken: a kind this host has no interface for yet is kept with its raw create/destroy.
const ClutterplanPluginInfo kInfo = {
    CLUTTERPLAN_PLUGIN_ABI_VERSION, "viewer",    "other_kind", "A plugin of another kind.",
    CLUTTERPLAN_FRAMEWORK_VERSION,  createNamed, destroyNamed};
#else
#error "define one BROKEN_* variant"
#endif

}  // namespace

extern "C" __attribute__((visibility("default"))) const ClutterplanPluginInfo*
clutterplan_plugin_info() {
  return &kInfo;
}
