// Benchmark: rasterise and write one 2048x1152 AOV frame of ~10k drops, next to the
// I/O floor measured by tests/bench/aov_vs_oiiotool.sh (oiiotool writing the same channels,
// types, compression and pixels). The last file written stays at $RIVULET_BENCH_AOV
// (default /tmp/rivulet_aov_bench.exr) for that script.
#include <cstdlib>
#include <string>

#include <benchmark/benchmark.h>

#include "drop_scene.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_writer.h"

namespace {

using namespace rivulet;

struct Scene : bench::DropScene {
  field::RasterSpec raster{2048, 1152, bench::kPaneW, bench::kPaneH};
  field::AovOptions options;

  explicit Scene(int n) : DropScene(n) {}
  // As the sim does per frame: a new height field, the AOV planes' memory reused.
  void rasterise(field::AovFrame& frame) const {
    const field::HeightField h(drops, &film);
    field::rasterise_aovs(h, &grid, raster, options, frame);
  }
};

// One frame buffer for the whole process, as `rivulet sim` keeps one from frame to frame (the
// first frame's page faults would otherwise be charged to every benchmark run).
field::AovFrame& frame_buffer() {
  static field::AovFrame frame;
  return frame;
}

std::string out_path() {
  const char* p = std::getenv("RIVULET_BENCH_AOV");
  return p ? p : "/tmp/rivulet_aov_bench.exr";
}

void BM_Rasterise(benchmark::State& state) {
  const Scene scene(static_cast<int>(state.range(0)));
  field::AovFrame& frame = frame_buffer();
  for (auto _ : state) {
    scene.rasterise(frame);
    benchmark::DoNotOptimize(frame.planes[0].data());
  }
}

void BM_Write(benchmark::State& state) {
  const Scene scene(10000);
  field::AovFrame& frame = frame_buffer();
  scene.rasterise(frame);
  for (auto _ : state) io::write_aov_exr(out_path(), frame, scene.header, io::AovCompression::Zip);
}

void BM_RasteriseAndWrite(benchmark::State& state) {
  const Scene scene(static_cast<int>(state.range(0)));
  field::AovFrame& frame = frame_buffer();
  for (auto _ : state) {
    scene.rasterise(frame);
    io::write_aov_exr(out_path(), frame, scene.header, io::AovCompression::Zip);
  }
}

BENCHMARK(BM_Rasterise)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_Write)->Unit(benchmark::kMillisecond)->UseRealTime();
// Last, so the file left behind is the 10k-drop frame.
BENCHMARK(BM_RasteriseAndWrite)->Arg(10000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
