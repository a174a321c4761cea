// Benchmark: the droplet simulation on the sim-speed scene - N drops of 2-10 uL started 6 mm
// apart on a vertical coated pane (105/80 degrees), 24 fps x 8 substeps, one thread - reporting
// droplet-substeps per second (N x substeps simulated per second of wall time, as the
// sim-speed acceptance check counts them) and live drop-substeps per second (the drops actually
// present, which fall as the sliding ones sweep up the resting ones).
#include <cmath>

#include <benchmark/benchmark.h>
#include <oneapi/tbb/global_control.h>

#include "rivulet/sim/simulation.h"

namespace {

using namespace rivulet;

sim::SimParams scene(int n) {
  const int side = static_cast<int>(std::sqrt(static_cast<double>(n))) + 1;
  sim::SimParams p;
  p.seed = 5;
  p.pane.width_m = p.pane.height_m = side * 0.006;
  p.pane.tilt_deg = 90;
  p.surface.advancing_deg = 105;
  p.surface.receding_deg = 80;
  p.surface.grid_cols = p.surface.grid_rows = 10;
  p.environment.humidity = 0.8;
  for (int k = 0; k < n; ++k) {
    p.drops.push_back(
        {0.003 + (k / side) * 0.006, 0.003 + (k % side) * 0.006, (4 + k % 7) * 1e-9, 0, 0});
  }
  return p;
}

void BM_SimIssueScene(benchmark::State& state) {
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  const int n = static_cast<int>(state.range(0));
  const int frames = 24;
  const sim::SimParams params = scene(n);
  double live = 0;
  for (auto _ : state) {
    state.PauseTiming();
    sim::Simulation sim(params);
    state.ResumeTiming();
    for (int f = 0; f < frames; ++f) {
      sim.step_frame();
      live += static_cast<double>(sim.drops().size()) * params.time.substeps;
    }
    benchmark::DoNotOptimize(sim.drops().data());
  }
  state.counters["drop_substeps_per_s"] = benchmark::Counter(
      static_cast<double>(n) * frames * params.time.substeps * state.iterations(),
      benchmark::Counter::kIsRate);
  state.counters["live_drop_substeps_per_s"] =
      benchmark::Counter(live, benchmark::Counter::kIsRate);
}

// The same drops, all resting (2-6 uL stay pinned at 105/80): the per-drop cost of a substep
// without any merging.
void BM_SimResting(benchmark::State& state) {
  tbb::global_control one_core(tbb::global_control::max_allowed_parallelism, 1);
  const int n = static_cast<int>(state.range(0));
  sim::SimParams params = scene(n);
  for (std::size_t k = 0; k < params.drops.size(); ++k) {
    params.drops[k].volume_m3 = (2 + static_cast<double>(k % 5)) * 1e-9;
  }
  sim::Simulation sim(params);
  for (auto _ : state) sim.step_frame();
  state.counters["drop_substeps_per_s"] =
      benchmark::Counter(static_cast<double>(n) * params.time.substeps * state.iterations(),
                         benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_SimIssueScene)
    ->Arg(10000)
    ->Arg(50000)
    ->Arg(100000)
    ->Arg(200000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimResting)->Arg(10000)->Arg(100000)->Arg(200000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
