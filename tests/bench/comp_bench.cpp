// Benchmarks of one 2K comp frame in the working space: refract, refract with
// defocus, distort, and raytrace (meshing the level set of 10k caps and tracing), on the drop
// layout of the acceptance check (a 100 x 100 grid of 2-10 uL drops on a 0.4 m pane). The whole
// command, side by side with oiiotool's warp pipeline, is tests/bench/comp_vs_oiiotool.sh.
#include <cmath>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "../comp/comp_fixtures.h"
#include "rivulet/comp/compositor.h"
#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/comp/optics/raytrace_optics.h"
#include "rivulet/comp/optics/refract_optics.h"
#include "rivulet/comp/trails.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/sim/cap.h"

namespace rivulet::comp {
namespace {

constexpr int kW = 2048, kH = 1556;
constexpr double kPaneW = 0.4, kPaneH = 0.30390625, kTheta = 85.0;

std::vector<sim::Droplet> drops_10k() {
  std::vector<sim::Droplet> drops;
  for (int i = 0; i < 10000; ++i) {
    sim::Droplet d;
    d.id = static_cast<std::uint64_t>(i);
    d.x_m = 0.01 + 0.38 * (i % 100) / 99.0;
    d.y_m = 0.01 + 0.28 * (i / 100) / 99.0;
    d.volume_m3 = (2 + i % 9) * 1e-9;
    d.contact_angle_rad = kTheta * M_PI / 180.0;
    drops.push_back(d);
  }
  return drops;
}

struct Shot {
  io::Plate plate = testing::gradient_plate(kW, kH);
  std::vector<sim::Droplet> drops = drops_10k();
  WaterField water;
  PaneGeometry geometry{kW, kH, testing::glass(kPaneW, kPaneH), CameraSpec{}};

  Shot() {
    const field::HeightField hf(drops, nullptr);
    field::AovFrame aov = field::rasterise_aovs(hf, nullptr, {kW, kH, kPaneW, kPaneH}, {});
    water = blend_water(std::move(aov), {}, TrailOptions{1, 0.07}, kPaneW, kPaneH);
  }
};

const Shot& shot() {
  static const Shot s;
  return s;
}

void run_frame(benchmark::State& state, const DropOptics& optics, const PaneGeometry& g) {
  const Shot& s = shot();
  LookSettings look;
  LayerSet layers;
  for (auto _ : state) {
    CompResult r = composite_frame(s.plate, s.water, g, optics, look, layers);
    benchmark::DoNotOptimize(r.beauty.rgba.data());
  }
}

void BM_Refract2K(benchmark::State& state) {
  const Shot& s = shot();
  const RefractOptics optics(OpticsContext{s.geometry, s.water, {}});
  run_frame(state, optics, s.geometry);
}
BENCHMARK(BM_Refract2K)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RefractDefocus2K(benchmark::State& state) {
  const Shot& s = shot();
  const PaneGeometry g(kW, kH, testing::glass(kPaneW, kPaneH),
                       CameraSpec{35, 36, 2.8, std::nullopt});
  const RefractOptics optics(OpticsContext{g, s.water, {}});
  run_frame(state, optics, g);
}
BENCHMARK(BM_RefractDefocus2K)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Distort2K(benchmark::State& state) {
  const Shot& s = shot();
  auto optics = make_drop_optics(CompMode::Distort, OpticsContext{s.geometry, s.water, {}});
  run_frame(state, *optics, s.geometry);
}
BENCHMARK(BM_Distort2K)->Unit(benchmark::kMillisecond)->UseRealTime();

openvdb::FloatGrid::Ptr level_set_10k() {
  const double face = -shot().geometry.glass().thickness_m;
  auto grid = testing::level_set_grid(0.25e-3);
  for (const sim::Droplet& d : shot().drops) {
    const double a = sim::cap_from_volume(d.volume_m3, d.contact_angle_rad).base_radius_m;
    testing::add_cap_level_set(*grid, d.x_m, d.y_m, face, a, kTheta, -1.0);
  }
  openvdb::tools::signedFloodFill(grid->tree());
  return grid;
}

void BM_MeshBuild10k(benchmark::State& state) {
  static const auto grid = level_set_10k();
  for (auto _ : state) {
    DropletMesh mesh(*grid, -shot().geometry.glass().thickness_m);
    state.counters["triangles"] = static_cast<double>(mesh.triangle_count());
  }
}
BENCHMARK(BM_MeshBuild10k)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Raytrace2K(benchmark::State& state) {
  static const auto grid = level_set_10k();
  const Shot& s = shot();
  for (auto _ : state) {
    auto mesh = std::make_shared<DropletMesh>(*grid, -s.geometry.glass().thickness_m);
    const RaytraceOptics optics(OpticsContext{s.geometry, s.water, {}}, mesh);
    CompResult r = composite_frame(s.plate, s.water, s.geometry, optics, LookSettings{}, {});
    benchmark::DoNotOptimize(r.beauty.rgba.data());
  }
}
BENCHMARK(BM_Raytrace2K)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace rivulet::comp

BENCHMARK_MAIN();
