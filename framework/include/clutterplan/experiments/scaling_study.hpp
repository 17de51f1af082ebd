#pragma once
// How the time per evaluation grows with the number of objects O and of uncertainty samples N
// (the paper's Section II-C: collision tests on the order of (O × N)²). Random scenes whose area
// grows with O so the density stays the paper's (6 objects in 0.4 m × 0.5 m).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "clutterplan/core/export.hpp"
#include "clutterplan/experiments/bench_runner.hpp"

namespace clutterplan {

/// What runScalingStudy measures: every object count × sample count, on a few scenes each.
struct ScalingOptions {
  std::vector<int> objects = {6, 12, 24, 48};  ///< objects per scene, O (each ≥ 1)
  std::vector<int> samples = {0, 5, 10, 20};  ///< uncertainty samples per object
  int scenesPerCell = 3;                      ///< scene k of a row: seed + k (same for every N)
  std::uint64_t seed = 1;                     ///< seed of each row's first scene
  PoseUncertainty uncertainty{0.002, 0.002, 0.0349};  ///< σ of every object's pose (2 mm, 2°)
  std::shared_ptr<const ActionPrimitive> primitive;   ///< the paper: clutter_grasp
  BenchPushModelFactory pushModel;                    ///< empty: the engine
  std::function<void(std::size_t done, std::size_t total)> progress;  ///< in scenes
};

/// The placement area for `objects` at the paper's density: 0.4 m × 0.5 m scaled by
/// sqrt(objects / 6) on each side.
CLUTTERPLAN_API std::pair<double, double> scaledArea(int objects);

/// One objects × samples cell of the study, every candidate of its scenes evaluated.
struct ScalingCell {
  int objects = 0;                   ///< objects per scene, O
  int samples = 0;                   ///< uncertainty samples per object, N
  double areaX = 0.0;                ///< placement area, x extent [m] (scaledArea)
  double areaY = 0.0;                ///< placement area, y extent [m]
  int scenes = 0;                    ///< scenes in the cell (ScalingOptions::scenesPerCell)
  int evaluations = 0;               ///< over the cell's scenes
  int feasible = 0;                  ///< of them, the feasible ones
  double medianTimePerEvaluationS = 0.0;  ///< median over the scenes of each scene's mean
  double meanTimePerEvaluationS = 0.0;    ///< over every evaluation of the cell
  std::string commonestRejection;         ///< reason code rejecting the most candidates
  double commonestRejectionShare = 0.0;   ///< its count over `evaluations` (0–1)
};

/// What runScalingStudy measured.
struct ScalingResult {
  std::vector<ScalingCell> cells;  ///< objects-major
  std::string primitive;           ///< ActionPrimitive::name()
  PoseUncertainty uncertainty;     ///< ScalingOptions::uncertainty
  double seconds = 0.0;            ///< the whole study, wall time [s]
};

/// One thread throughout (timings are the point). Throws InvalidArgument for empty lists, a
/// count below 1 (samples below 0), or no primitive.
CLUTTERPLAN_API ScalingResult runScalingStudy(const ScalingOptions& options);

/// One CSV row per cell, header included.
CLUTTERPLAN_API std::string scalingCsv(const ScalingResult& result);
/// A table of median µs per evaluation (objects × samples) and the same per object sample
/// (O × (N + 1)), which is flat when growth is linear in O × N.
CLUTTERPLAN_API std::string scalingMarkdown(const ScalingResult& result, const std::string& command);
/// Median time per evaluation against O × (N + 1), one series per N.
CLUTTERPLAN_API std::string scalingSvg(const ScalingResult& result);

}  // namespace clutterplan
