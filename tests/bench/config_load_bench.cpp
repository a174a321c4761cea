// Benchmark: reading a scripted scene of N drops (the sim-speed acceptance check's config: a
// 100x-style grid of `- { x_m: ..., y_m: ..., volume_ul: ... }` items) - parsing with libyaml,
// resolving against the simulation's schema, hashing the canonical text and reading the drops
// into SimParams. The start-up of `rivulet sim` that the check subtracts; it should be linear.
#include <cmath>
#include <string>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/sim/sim_config.h"

namespace {

using namespace rivulet;

std::string scene_yaml(int n) {
  const int side = static_cast<int>(std::sqrt(static_cast<double>(n))) + 1;
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "seed: 5\ntime: {{ fps: 24, substeps: 8 }}\n"
                 "pane: {{ width_m: {:.4f}, height_m: {:.4f}, tilt_deg: 90 }}\n"
                 "surface: {{ advancing_deg: 105, receding_deg: 80, grid: [10, 10] }}\n"
                 "environment: {{ humidity: 0.8 }}\ndrops:\n",
                 side * 0.006, side * 0.006);
  for (int k = 0; k < n; ++k) {
    fmt::format_to(std::back_inserter(out), "  - {{ x_m: {:.4f}, y_m: {:.4f}, volume_ul: {} }}\n",
                   0.003 + (k / side) * 0.006, 0.003 + (k % side) * 0.006, 4 + k % 7);
  }
  return fmt::to_string(out);
}

void BM_ConfigLoadResolveHash(benchmark::State& state) {
  const std::string yaml = scene_yaml(static_cast<int>(state.range(0)));
  const core::Schema schema = sim::sim_schema();
  for (auto _ : state) {
    const core::Config config = core::Config::load_string(yaml, "scene.yaml", {});
    const core::ResolvedConfig resolved = schema.resolve(config);
    benchmark::DoNotOptimize(resolved.hash());
    const sim::SimParams params = sim::params_from_config(resolved, &config);
    benchmark::DoNotOptimize(params.drops.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["bytes"] = static_cast<double>(yaml.size());
}
BENCHMARK(BM_ConfigLoadResolveHash)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void BM_ConfigParseOnly(benchmark::State& state) {
  const std::string yaml = scene_yaml(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(core::Config::load_string(yaml, "scene.yaml", {}).root().size());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_ConfigParseOnly)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
