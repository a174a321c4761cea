// Benchmark: rasterise and write one 2048x1152 AOV frame of ~10k drops (issue #4), next to the
// I/O floor measured by tests/bench/aov_vs_oiiotool.sh (oiiotool writing the same channels,
// types, compression and pixels). The last file written stays at $RIVULET_BENCH_AOV
// (default /tmp/rivulet_aov_bench.exr) for that script.
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#include <benchmark/benchmark.h>

#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_writer.h"

namespace {

using namespace rivulet;

constexpr double kPaneW = 1.0, kPaneH = 0.5625;  // 16:9, 0.49 mm pixels at 2048x1152

struct Scene {
  std::vector<sim::Droplet> drops;
  sim::SurfaceGrid grid{200, 112, kPaneW, kPaneH};
  field::RasterSpec raster{2048, 1152, kPaneW, kPaneH};
  field::AovOptions options;
  io::AovHeader header;

  explicit Scene(int n) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0, 1);
    drops.resize(n);
    for (int k = 0; k < n; ++k) {
      sim::Droplet& d = drops[k];
      d.id = k + 1;
      d.x_m = u(rng) * kPaneW;
      d.y_m = u(rng) * kPaneH;
      d.volume_m3 = 0.1e-9 * std::pow(200.0, u(rng));  // 0.1 to 20 uL, log-uniform
      d.contact_angle_rad = (55 + 25 * u(rng)) * 3.14159265358979 / 180;
      d.moving = u(rng) < 0.2;
      d.vy_m_s = d.moving ? -0.05 * u(rng) : 0;
    }
    for (std::size_t c = 0; c < grid.film_m.size(); ++c) {
      grid.film_m[c] = u(rng) < 0.3 ? 20e-6 * u(rng) : 0;
      grid.affinity[c] = 0.5 + 0.5 * u(rng);
    }
    header.frame = 1;
    header.pane_width_m = kPaneW;
    header.pane_height_m = kPaneH;
    header.glass_thickness_m = 0.005;
    header.version = "bench";
  }
  // As the sim does per frame: a new height field, the AOV planes' memory reused.
  void rasterise(field::AovFrame& frame) const {
    const field::HeightField h(drops, &grid);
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
