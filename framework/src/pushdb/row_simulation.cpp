#include "pushdb/row_simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "clutterplan/core/error.hpp"

namespace clutterplan::pushdb_detail {

namespace {

// Trims a simulated trajectory: the shortest prefix after which a tail rule, applied to the
// last kept sample as it is stored (quantised), reproduces every remaining sample within half a
// quantisation step, as close as a stored sample is.
struct Trimmed {
  std::size_t count;
  Tail tail;
};

Trimmed trimTrajectory(const std::vector<SampleRecord>& s, double spacing) {
  const std::size_t n = s.size();
  if (n <= 1) return {n, Tail::kNone};
  constexpr double kInf = std::numeric_limits<double>::infinity();
  struct Range {
    double lo = kInf;
    double hi = -kInf;
    void add(double v) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    bool within(double anchor, double tolerance) const {
      return anchor - tolerance <= lo && hi <= anchor + tolerance;
    }
  };
  const double positionTolerance = 0.5 * kPositionQuantum;
  const double yawTolerance = 0.5 * kYawQuantum;
  // Ranges of the samples after the anchor a: x, y, yaw, and x − i·spacing (carried).
  Range x, y, yaw, carriedX;
  std::size_t rest = n - 1;
  std::size_t carried = n - 1;
  for (std::size_t a = n - 1; a-- > 0;) {
    const SampleRecord& next = s[a + 1];
    x.add(next.x);
    y.add(next.y);
    yaw.add(next.yaw);
    carriedX.add(next.x - static_cast<double>(a + 1) * spacing);
    const SampleRecord anchor{quantised(s[a].x, kPositionQuantum),
                              quantised(s[a].y, kPositionQuantum),
                              quantised(s[a].yaw, kYawQuantum)};
    if (!y.within(anchor.y, positionTolerance) || !yaw.within(anchor.yaw, yawTolerance)) continue;
    if (x.within(anchor.x, positionTolerance)) rest = a;
    if (carriedX.within(anchor.x - static_cast<double>(a) * spacing, positionTolerance)) {
      carried = a;
    }
  }
  if (rest == n - 1 && carried == n - 1) return {n, Tail::kNone};
  if (rest <= carried) return {rest + 1, Tail::kRest};
  return {carried + 1, Tail::kCarried};
}

std::uint32_t sampleCountOf(std::size_t n) {
  CLUTTERPLAN_INVARIANT(n <= std::numeric_limits<std::uint32_t>::max(), "samples per row");
  return static_cast<std::uint32_t>(n);
}

}  // namespace

BuiltRow simulateRow(PushSimulator& simulator, const ContactRegion& region,
                     const PushTableInputs& inputs, double y, double yaw) {
  BuiltRow row;
  row.record.graspableTravel = -1.0;
  const auto iv = region.at(y, yaw);
  if (!iv) return row;
  PushOptions push;
  push.distance = inputs.grid.distance;
  push.step = inputs.grid.simulationStep;
  push.sampleSpacing = inputs.grid.sampleSpacing;
  const PushResult result = simulator.push(Pose2(iv->hi, y, yaw), push);
  const long samplesPerPush = std::lround(inputs.grid.distance / inputs.grid.sampleSpacing) + 1;
  CLUTTERPLAN_INVARIANT(static_cast<long>(result.trajectory.size()) == samplesPerPush,
                        fmt::format("push table: expected {} samples, the engine gave {}",
                                    samplesPerPush, result.trajectory.size()));
  std::vector<SampleRecord> samples;
  samples.reserve(result.trajectory.size());
  for (const PushSample& s : result.trajectory) {
    // The yaw unwrapped along the row: its steps are small, so they code short.
    const double unwrapped =
        samples.empty() ? s.X_H0O.yaw()
                        : samples.back().yaw + wrapAngle(s.X_H0O.yaw() - samples.back().yaw);
    samples.push_back({s.X_H0O.x(), s.X_H0O.y(), unwrapped});
  }
  const Trimmed t = trimTrajectory(samples, inputs.grid.sampleSpacing);
  samples.resize(t.count);
  row.coded = encodeRow(samples);
  row.record.contactX = iv->hi;
  row.record.rearX = iv->lo;
  row.record.graspableTravel = result.graspableTravel ? *result.graspableTravel : -1.0;
  row.record.sampleCount = sampleCountOf(samples.size());
  row.record.tail = static_cast<std::uint8_t>(t.tail);
  row.record.flags = static_cast<std::uint8_t>(kRowContact | (result.moved ? kRowMoved : 0));
  row.record.firstPart = static_cast<std::uint16_t>(iv->hiPart + 1);
  return row;
}

}  // namespace clutterplan::pushdb_detail
