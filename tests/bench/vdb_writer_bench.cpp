// Benchmark: one frame's VDB of ~10k drops: building the `droplets` level set from the
// height field (BM_BuildLevelSet) and writing the whole file through core::AtomicFile
// (BM_WriteVdb), at the default 0.25 mm voxel and at coarser voxels. The file is left at
// $RIVULET_BENCH_VDB (default /tmp/rivulet_vdb_bench.vdb) for `vdb_print`.
#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>

#include "drop_scene.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/vdb_level_set.h"
#include "rivulet/io/vdb_writer.h"

namespace {

using namespace rivulet;

std::string out_path() {
  const char* p = std::getenv("RIVULET_BENCH_VDB");
  return p ? p : "/tmp/rivulet_vdb_bench.vdb";
}

double voxel_m(const benchmark::State& state) {
  return state.range(1) * 1e-5;
}

void BM_BuildLevelSet(benchmark::State& state) {
  const bench::DropScene scene(static_cast<int>(state.range(0)));
  io::LevelSetOptions o;
  o.voxel_m = voxel_m(state);
  o.glass_thickness_m = scene.header.glass_thickness_m;
  std::size_t active = 0;
  for (auto _ : state) {
    const field::HeightField h(scene.drops, nullptr);
    const io::DropletGrids g = io::build_droplet_grids(h, o);
    active = g.droplets->activeVoxelCount();
    benchmark::DoNotOptimize(active);
  }
  state.counters["active_voxels"] = static_cast<double>(active);
}

void BM_WriteVdb(benchmark::State& state) {
  const bench::DropScene scene(static_cast<int>(state.range(0)));
  io::VdbOptions o;
  o.voxel_m = voxel_m(state);
  for (auto _ : state) {
    const field::HeightField h(scene.drops, nullptr);
    io::write_vdb(out_path(), h, scene.header, o);
  }
}

// Args: drops, voxel edge in units of 10 um (25: the default 0.25 mm).
BENCHMARK(BM_BuildLevelSet)
    ->Args({10000, 25})
    ->Args({10000, 50})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
// Last, so the file left behind is the default 10k-drop frame.
BENCHMARK(BM_WriteVdb)
    ->Args({10000, 50})
    ->Args({10000, 25})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
