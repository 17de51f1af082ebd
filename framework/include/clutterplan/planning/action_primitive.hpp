#pragma once
// The extension point for planners: an action primitive enumerates candidate actions for a scene
// and evaluates one. Primitives are usually loaded from plugins (clutterplan/planning/plugin.hpp).
#include <memory>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/planning/grasp.hpp"
#include "clutterplan/planning/parameters.hpp"
#include "clutterplan/planning/planning_context.hpp"

namespace clutterplan {

class CLUTTERPLAN_API ActionPrimitive {
 public:
  virtual ~ActionPrimitive();

  /// Unique name, used in scene files and on the command line (e.g. "clutter_grasp").
  virtual std::string name() const = 0;
  /// One sentence for `clutterplan plugins`.
  virtual std::string description() const = 0;
  /// Parameters a scene's `planner.params.<name>` may set. Default: none.
  virtual std::vector<ParameterDecl> parameters() const;

  /// Candidate actions, in a fixed order (the planner shuffles them with the scene's seed).
  /// Default: every approach direction × lateral offset of the scene's planner section.
  virtual std::vector<GraspCandidate> candidates(const PlanningContext& context) const;

  /// Evaluates one candidate. Called concurrently from several threads: must not modify shared
  /// state. Rejections are outcomes (reason code and sentence), not exceptions.
  virtual CandidateEvaluation evaluate(const PlanningContext& context,
                                       const GraspCandidate& candidate) const = 0;
};

/// The default candidate list: approach directions × lateral offsets, approach-major.
CLUTTERPLAN_API std::vector<GraspCandidate> gridCandidates(const Scene& scene);

}  // namespace clutterplan
