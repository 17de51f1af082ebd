// Mechanics hot paths: one quasi-static contact solve (1, 2, 3 contacts) and one 0.5 m gripper
// push. Run: build-mech/bin/bench_mechanics --benchmark_repetitions=5
// --benchmark_report_aggregates_only
#include <benchmark/benchmark.h>

#include <array>

#include "clutterplan/mechanics/contact_solver.hpp"
#include "clutterplan/mechanics/limit_surface.hpp"
#include "clutterplan/mechanics/push_simulator.hpp"

namespace clutterplan {
namespace {

const double kC = limitSurfaceRadius(Box(Vec2(0.09, 0.09)), PressureDistribution::kUniform);

// 1: an off-centre point push that slides; 2: a flat face pushed at 45° (both ends slide);
// 3: the face on the palm plus a finger sliding along the object's side.
const std::array<ContactInput, 3> kContacts{
    ContactInput{Vec2(-0.045, -0.03), Vec2(1, 0), Vec2(1.0, 0.8), 0.6},
    ContactInput{Vec2(-0.045, 0.045), Vec2(1, 0), Vec2(1.0, 0.8), 0.6},
    ContactInput{Vec2(0.01, -0.045), Vec2(0, 1), Vec2(1.0, 0.8), 0.6}};

void BM_SolveContacts(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::span<const ContactInput> contacts(kContacts.data(), count);
  for (auto _ : state) {
    ContactSolution s = solveContacts(kC, contacts);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_SolveContacts)->Arg(1)->Arg(2)->Arg(3);

// The mass-at-centre path (c = 0) with the same contacts.
void BM_SolveContactsMassAtCentre(benchmark::State& state) {
  const auto count = static_cast<std::size_t>(state.range(0));
  const std::span<const ContactInput> contacts(kContacts.data(), count);
  for (auto _ : state) {
    ContactSolution s = solveContacts(0.0, contacts);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_SolveContactsMassAtCentre)->Arg(1)->Arg(2)->Arg(3);

// A 7×5 cm box 2 cm in front of the palm, tilted 30° and off-centre: it is in contact for almost
// the whole 0.5 m push (turns onto the palm, then is carried). Argument 0: every step integrated;
// 1: the default, which ends the integration once the box is carried steadily.
void BM_GripperPush(benchmark::State& state) {
  const Box box(Vec2(0.07, 0.05));
  PushSimulator simulator(Hand::pr2(), box, PressureDistribution::kUniform, 0.6);
  const Pose2 start(0.07, 0.015, degToRad(30.0));
  PushOptions options;
  options.extrapolateSteadyStates = state.range(0) != 0;
  PushDiagnostics diagnostics;
  for (auto _ : state) {
    PushResult r = simulator.push(start, options);
    diagnostics = r.diagnostics;
    benchmark::DoNotOptimize(r);
  }
  state.counters["contact_steps"] = diagnostics.steps;
  state.counters["steady_steps"] = diagnostics.steadySteps;
}
BENCHMARK(BM_GripperPush)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// The same push through the one-shot wrapper (builds the outlines each time).
void BM_GripperPushOneShot(benchmark::State& state) {
  const Box box(Vec2(0.07, 0.05));
  const Hand hand = Hand::pr2();
  const Pose2 start(0.07, 0.015, degToRad(30.0));
  for (auto _ : state) {
    PushResult r = simulatePush(hand, box, PressureDistribution::kUniform, 0.6, start);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_GripperPushOneShot)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace clutterplan

BENCHMARK_MAIN();
