// Benchmark: merging (sim/merge.h) of N drops at one point - the worst placement for a grid hash -
// against N drops scattered over the pane, reporting time and the merge's memory: its buffers per
// drop (MergeGrid::scratch_bytes) and the growth of the process's peak resident set over the run.
#include <sys/resource.h>

#include <cmath>

#include <benchmark/benchmark.h>

#include "rivulet/sim/merge.h"

namespace {

using namespace rivulet;

long peak_rss_kib() {
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

void run_merge(benchmark::State& state, bool coincident) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const double pane_m = 0.5;
  std::vector<sim::Droplet> start(n);
  for (std::size_t i = 0; i < n; ++i) {
    start[i].id = i + 1;
    start[i].volume_m3 = 4e-9;
    // Scattered: a golden-ratio lattice over the pane, 1 mm radius drops: apart at 10k and 50k,
    // touching in chains at 200k.
    start[i].x_m = coincident
                       ? 0.25
                       : pane_m * ((i * 0.6180339887498949) - std::floor(i * 0.6180339887498949));
    start[i].y_m =
        coincident ? 0.25 : pane_m * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
  }
  const long rss_before_kib = peak_rss_kib();
  sim::MergeGrid grid;
  std::size_t merged = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::vector<sim::Droplet> drops = start;
    std::vector<double> radius(n, 1e-3);
    std::vector<std::uint8_t> active(n, 1), alive(n, 1);
    state.ResumeTiming();
    merged = grid.merge(drops, radius, active, alive, pane_m, pane_m);
    benchmark::DoNotOptimize(drops.data());
  }
  state.counters["merged"] = static_cast<double>(merged);
  state.counters["scratch_bytes_per_drop"] =
      static_cast<double>(grid.scratch_bytes()) / static_cast<double>(n);
  state.counters["peak_rss_growth_mib"] =
      static_cast<double>(peak_rss_kib() - rss_before_kib) / 1024.0;
  state.counters["drops_per_s"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_MergeCoincident(benchmark::State& state) {
  run_merge(state, true);
}
void BM_MergeScattered(benchmark::State& state) {
  run_merge(state, false);
}

}  // namespace

BENCHMARK(BM_MergeCoincident)->Arg(10000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MergeScattered)->Arg(10000)->Arg(50000)->Arg(200000)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
