#pragma once
// The extension point for planners: an action primitive proposes candidate actions for a scene
// and evaluates one. Primitives are usually loaded from plugins (clutterplan/planning/plugin.hpp;
// docs/plugins.md shows a complete one).
//
// Life cycle, as OMPL's planners: construct, setup() with parameter values (the registry's
// instances come set up with the declared defaults), then candidates() and evaluate() any number
// of times, concurrently, for any planning context.
#include <memory>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/action.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/planning/planning_context.hpp"
#include "clutterplan/planning/termination.hpp"

namespace clutterplan {

/// What a planner asks of one evaluation.
struct EvaluationRequest {
  /// Checked between the evaluation's steps; once true, the outcome is reason::kBudgetExhausted.
  TerminationCondition stop;
  /// Also predict the state after the action (ActionOutcome::next) when it is feasible, from
  /// predictions the model stands by alone (no bounded lookups).
  bool predictNextState = false;
  /// Objects the action pushes must keep at least this far from every obstacle and every other
  /// object [m], except from those they start within it of (objects touching before the push
  /// are held to touching only). A task planner asks for it where later actions build on the
  /// predicted state: a prediction's error then does not make objects it leaves apart touch.
  double pushClearance = 0.0;
};

/// Which object a primitive's actions are aimed at.
enum class ActsOn {
  kTarget,       ///< the scene's target (grasps)
  kOtherObject,  ///< one object other than the target, named by each candidate (pushes, pick-ups)
};

/// "target" or "other_object", as plugin listings write `acts_on`.
CLUTTERPLAN_API const char* toString(ActsOn actsOn);

/// What a primitive's actions may do, declared once; task planners choose by it, never by name.
struct PrimitiveCapabilities {
  bool movesTarget = false;   ///< the hand may push the target
  bool movesOthers = false;   ///< the hand may push objects other than the target
  bool graspsTarget = false;  ///< a feasible action ends with the target held (a plan's last step)
  /// A feasible action lifts the object it acts on and sets it down elsewhere
  /// (PlannedAction::X_WH_place); the hand then returns to its rest pose above the scene.
  bool placesObject = false;
  ActsOn actsOn = ActsOn::kTarget;  ///< which object its candidates aim at
};

/// A primitive's identity, written once as a `static constexpr PrimitiveInfo kInfo` member of
/// the class: the constructor passes it to ActionPrimitive and CLUTTERPLAN_PRIMITIVE_PLUGIN
/// reads it.
struct PrimitiveInfo {
  const char* name;                    ///< unique, used in scene files and on the command line
  const char* description;             ///< one sentence for `clutterplan plugins`
  PrimitiveCapabilities capabilities;  ///< what its actions may do
};

/// An action primitive: proposes candidate actions for a planning context and evaluates each.
/// Construct, setup(), then candidates() and evaluate() any number of times, concurrently.
class CLUTTERPLAN_API ActionPrimitive {
 public:
  /// Takes name, description and capabilities from `info` (a null string becomes empty).
  explicit ActionPrimitive(const PrimitiveInfo& info);
  virtual ~ActionPrimitive();
  ActionPrimitive(const ActionPrimitive&) = delete;
  ActionPrimitive& operator=(const ActionPrimitive&) = delete;

  /// The unique name (PrimitiveInfo::name).
  const std::string& name() const { return name_; }
  /// One sentence for `clutterplan plugins` (PrimitiveInfo::description).
  const std::string& description() const { return description_; }
  /// What its actions may do (PrimitiveInfo::capabilities).
  const PrimitiveCapabilities& capabilities() const { return capabilities_; }

  /// Parameters a scene's `planner.params.<name>` may set. Default: none.
  virtual std::vector<ParameterDecl> parameters() const;

  /// Takes the parameter values to plan with (declared by parameters(); throws InvalidArgument
  /// for a set of other declarations), then calls configure(). Not concurrent with planning.
  void setup(ParameterSet values);
  /// Whether setup() has succeeded; the planners refuse a primitive that is not set up.
  bool isSetup() const { return isSetup_; }
  /// The values of the last setup(); throws InternalError before the first.
  const ParameterSet& parameterValues() const;

  /// Candidate actions, in a fixed order (the planner shuffles them with the scene's seed).
  /// Default: every approach direction × lateral offset of the scene's planner section, aimed at
  /// the target.
  virtual std::vector<ActionCandidate> candidates(const PlanningContext& context) const;

  /// Evaluates one candidate in the context's state. Called concurrently from several threads:
  /// must not modify shared state. Rejections are outcomes (reason code and sentence), not
  /// exceptions. Long evaluations call `request.stop` between their steps and, once it is true,
  /// return reason::kBudgetExhausted. A feasible outcome carries the predicted next state when
  /// `request.predictNextState` asks for it.
  virtual ActionOutcome evaluate(const PlanningContext& context, const ActionCandidate& candidate,
                                 const EvaluationRequest& request) const = 0;

 protected:
  /// Reads what the primitive needs from the values of setup() (once, not on every evaluation).
  /// Default: nothing.
  virtual void configure(const ParameterSet& values);

 private:
  std::string name_;
  std::string description_;
  PrimitiveCapabilities capabilities_;
  ParameterSet values_;
  bool isSetup_ = false;
};

/// The default candidate list: approach directions × lateral offsets, approach-major, aimed at
/// the scene's target.
CLUTTERPLAN_API std::vector<ActionCandidate> gridCandidates(const Scene& scene);

}  // namespace clutterplan
