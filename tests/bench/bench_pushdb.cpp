// Push database benchmarks (docs/pushdb.md): pre-computation time for the paper's grid (5 mm,
// 10°, 0.5 m, 1 mm samples) per object and pressure distribution, file size, load time and lookup
// latency; with --errors, the lookup error against direct simulation at random off-grid poses.
//
//   bench_pushdb [--threads N] [--errors [--samples N]] [google-benchmark flags]
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "clutterplan/mechanics/push_simulator.hpp"
#include "clutterplan/pushdb/push_database.hpp"
#include "clutterplan/pushdb/push_table.hpp"

namespace clutterplan {
namespace {

int gThreads = 2;

const char* methodName(PushLookupMethod method);

struct NamedObject {
  const char* name;
  Shape shape;
};

// The shelf scene's objects (scenes/shelf.yaml) and a triangle, to cover a general polygon.
std::vector<NamedObject> objects() {
  return {{"juice_box_60x90", Box(Vec2(0.06, 0.09))},
          {"can_r33", Circle(0.033)},
          {"bottle_r35", Circle(0.035)},
          {"triangle", ConvexPolygon({Vec2(-0.03, -0.035), Vec2(0.045, 0.0), Vec2(-0.03, 0.035)})}};
}

const PressureDistribution kPressures[] = {PressureDistribution::kCenter,
                                           PressureDistribution::kPeriphery,
                                           PressureDistribution::kUniform};

PushTableInputs paperInputs(const Shape& shape, PressureDistribution pressure) {
  PushTableInputs in;
  in.hand = Hand::pr2();
  in.object = shape;
  in.pressure = pressure;
  in.friction = 0.6;
  in.grid = PushGridSpec{};  // the paper's grid
  return in;
}

std::map<std::string, std::shared_ptr<const PushTable>>& tableCache() {
  static std::map<std::string, std::shared_ptr<const PushTable>> cache;
  return cache;
}

std::shared_ptr<const PushTable> tableFor(int object, PressureDistribution pressure) {
  const auto objs = objects();
  const std::string name = fmt::format("{}/{}", objs[object].name, toString(pressure));
  auto& cache = tableCache();
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  auto table = PushTable::build(paperInputs(objs[object].shape, pressure), {gThreads, {}});
  cache[name] = table;
  return table;
}

void BM_Build(benchmark::State& state) {
  const auto objs = objects();
  const int object = static_cast<int>(state.range(0));
  const auto pressure = static_cast<PressureDistribution>(state.range(1));
  std::shared_ptr<const PushTable> table;
  for (auto _ : state) {
    table = PushTable::build(paperInputs(objs[object].shape, pressure), {gThreads, {}});
    benchmark::DoNotOptimize(table.get());
  }
  tableCache()[fmt::format("{}/{}", objs[object].name, toString(pressure))] = table;
  state.SetLabel(fmt::format("{} {} threads={}", objs[object].name, toString(pressure), gThreads));
  state.counters["rows"] = static_cast<double>(table->yCount() * table->yawCount());
  state.counters["rows_in_contact"] = static_cast<double>(table->rowsInContact());
  state.counters["file_MB"] = static_cast<double>(table->bytes().size()) / 1e6;
}

void BM_Load(benchmark::State& state) {
  const auto objs = objects();
  const int object = static_cast<int>(state.range(0));
  const auto table = tableFor(object, PressureDistribution::kCenter);
  const auto dir = std::filesystem::temp_directory_path() / "clutterplan-bench-pushdb";
  std::filesystem::create_directories(dir);
  const auto file = dir / "table.cpdb";
  table->save(file);
  for (auto _ : state) {
    auto loaded = PushTable::load(file, table->inputs());
    if (!loaded.table) state.SkipWithError(loaded.message.c_str());
    benchmark::DoNotOptimize(loaded.table.get());
  }
  state.SetLabel(fmt::format("{} {:.2f} MB", objs[object].name, table->bytes().size() / 1e6));
  std::filesystem::remove_all(dir);
}

// Random poses in front of the hand, from touching to 5 cm ahead, over the table's y range.
std::vector<std::pair<Pose2, double>> randomQueries(const PushTable& table, std::size_t n,
                                                    std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uy(table.y(0), table.y(table.yCount() - 1));
  std::uniform_real_distribution<double> uyaw(-kPi, kPi);
  std::uniform_real_distribution<double> uahead(0.0, 0.05);
  std::uniform_real_distribution<double> ud(0.05, 0.45);
  std::vector<std::pair<Pose2, double>> out;
  while (out.size() < n) {
    const double y = uy(rng);
    const double yaw = uyaw(rng);
    const auto contactX = table.contactX(y, yaw);
    if (!contactX) continue;  // never touched
    // Whole millimetres: the engine fails on a final partial step (see docs/pushdb.md).
    out.emplace_back(Pose2(*contactX + uahead(rng), y, yaw), std::round(ud(rng) * 1e3) * 1e-3);
  }
  return out;
}

void BM_Lookup(benchmark::State& state) {
  const int object = static_cast<int>(state.range(0));
  const auto method = static_cast<PushLookupMethod>(state.range(1));
  const auto table = tableFor(object, PressureDistribution::kCenter);
  const auto queries = randomQueries(*table, 1024, 7);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [X, d] = queries[i++ & 1023];
    benchmark::DoNotOptimize(table->predict(X, d, method));
  }
  state.SetLabel(fmt::format("{} {}", objects()[object].name, methodName(method)));
}

void registerBenchmarks() {
  const int count = static_cast<int>(objects().size());
  for (int o = 0; o < count; ++o) {
    for (PressureDistribution p : kPressures) {
      benchmark::RegisterBenchmark("BM_Build", BM_Build)
          ->Args({o, static_cast<int>(p)})
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  for (int o = 0; o < count; ++o) {
    benchmark::RegisterBenchmark("BM_Load", BM_Load)->Arg(o)->Unit(benchmark::kMicrosecond);
  }
  for (int o = 0; o < count; ++o) {
    for (int m = 0; m < 3; ++m) {
      benchmark::RegisterBenchmark("BM_Lookup", BM_Lookup)
          ->Args({o, m})
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Lookup error against direct simulation.

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return 0.0;
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

const char* methodName(PushLookupMethod method) {
  switch (method) {
    case PushLookupMethod::kNearestBodyOffset:
      return "nearest, body offset";
    case PushLookupMethod::kNearestHandOffset:
      return "nearest, hand offset";
    case PushLookupMethod::kBilinearBodyOffset:
      return "bilinear, body offset";
  }
  return "?";
}

void measureErrors(std::size_t samples) {
  struct Grid {
    const char* name;
    double yStep;
    double yawDeg;
  };
  const Grid grids[] = {{"10 mm / 20°", 0.010, 20.0},
                        {"5 mm / 10° (paper)", 0.005, 10.0},
                        {"2.5 mm / 5°", 0.0025, 5.0}};
  const PushLookupMethod methods[] = {PushLookupMethod::kNearestBodyOffset,
                                      PushLookupMethod::kNearestHandOffset,
                                      PushLookupMethod::kBilinearBodyOffset};
  fmt::print(
      "| object | pressure | grid | method | n | pos median [mm] | pos p95 [mm] | "
      "yaw median [deg] | yaw p95 [deg] | build [s] |\n");
  fmt::print("|---|---|---|---|---:|---:|---:|---:|---:|---:|\n");
  const auto objs = objects();
  for (std::size_t o = 0; o < objs.size(); ++o) {
    for (PressureDistribution pressure : kPressures) {
      for (const Grid& grid : grids) {
        const bool paper = grid.yStep == 0.005;
        // The grid knob is measured on the box only; every object gets the paper grid.
        if (!paper && o != 0) continue;
        PushTableInputs in = paperInputs(objs[o].shape, pressure);
        in.grid.yStep = grid.yStep;
        in.grid.yawStep = degToRad(grid.yawDeg);
        const auto start = std::chrono::steady_clock::now();
        const auto table = PushTable::build(in, {gThreads, {}});
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        auto queries = randomQueries(*table, samples, 11 + o);
        PushSimulator simulator(in.hand, in.object, pressure, in.friction);
        std::vector<PushResult> direct;
        std::vector<std::pair<Pose2, double>> kept;
        for (const auto& [X, d] : queries) {
          PushOptions options;
          options.distance = d;
          options.step = in.grid.simulationStep;
          options.sampleSpacing = in.grid.sampleSpacing;
          try {
            direct.push_back(simulator.push(X, options));
            kept.emplace_back(X, d);
          } catch (const std::exception& e) {
            fmt::print(stderr,
                       "direct simulation failed at ({:.17g}, {:.17g}, {:.17g}) d={:.17g}: {}\n",
                       X.x(), X.y(), X.yaw(), d, e.what());
          }
        }
        queries = kept;
        for (PushLookupMethod method : methods) {
          std::vector<double> pos, yaw;
          for (std::size_t i = 0; i < queries.size(); ++i) {
            const auto& [X, d] = queries[i];
            const Pose2 predicted = table->predict(X, d, method).X_H0O;
            const Pose2& truth = direct[i].finalPose();
            pos.push_back((predicted.translation() - truth.translation()).norm() * 1e3);
            yaw.push_back(std::abs(radToDeg(wrapAngle(predicted.yaw() - truth.yaw()))));
          }
          fmt::print("| {} | {} | {} | {} | {} | {:.2f} | {:.1f} | {:.2f} | {:.1f} | {:.2f} |\n",
                     objs[o].name, toString(pressure), grid.name, methodName(method),
                     queries.size(), quantile(pos, 0.5), quantile(pos, 0.95), quantile(yaw, 0.5),
                     quantile(yaw, 0.95), seconds);
        }
      }
    }
  }
}

}  // namespace
}  // namespace clutterplan

int main(int argc, char** argv) {
  bool errors = false;
  std::size_t samples = 400;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) {
      clutterplan::gThreads = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--errors") == 0) {
      errors = true;
    } else if (std::strcmp(argv[i], "--samples") == 0 && i + 1 < argc) {
      samples = static_cast<std::size_t>(std::atol(argv[++i]));
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (errors) {
    clutterplan::measureErrors(samples);
    return 0;
  }
  int restCount = static_cast<int>(rest.size());
  benchmark::Initialize(&restCount, rest.data());
  clutterplan::registerBenchmarks();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
