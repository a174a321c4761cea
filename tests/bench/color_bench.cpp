// Benchmark: convert one 2K plate (2048x1556) from ARRI LogC3 (EI800) to ACEScg in place with
// color::ColorSystem, next to `oiiotool --colorconvert` on the same frame and config,
// measured by tests/bench/color_vs_oiiotool.sh. The plate is $RIVULET_BENCH_PLATE (written by
// that script), or a made-up LogC-range frame when it is not set.
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "rivulet/color/color_system.h"
#include "rivulet/io/plate_reader.h"

namespace {

using namespace rivulet;

constexpr int kWidth = 2048, kHeight = 1556;

// The plate as interleaved RGBA, and its first three channels as RGB.
struct Frame {
  long width = kWidth, height = kHeight;
  std::vector<float> rgba, rgb;

  Frame() {
    if (const char* path = std::getenv("RIVULET_BENCH_PLATE"); path && *path) {
      const io::Plate plate = io::read_plate(path);
      width = plate.data_window.width();
      height = plate.data_window.height();
      rgba = plate.rgba;
    } else {
      rgba.resize(std::size_t(width) * height * 4);
      for (long y = 0; y < height; ++y)
        for (long x = 0; x < width; ++x) {
          float* p = &rgba[(std::size_t(y) * width + x) * 4];
          p[0] = 0.4f + 0.3f * std::sin(x / 40.0f);
          p[1] = 0.4f + 0.3f * std::cos(y / 30.0f);
          p[2] = 0.2f + 0.6f * float(x + y) / float(width + height);
          p[3] = 1.0f;
        }
    }
    rgb.resize(std::size_t(width) * height * 3);
    for (std::size_t i = 0; i < std::size_t(width) * height; ++i)
      for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = rgba[i * 4 + c];
  }
};

const Frame& frame() {
  static const Frame f;
  return f;
}

void convert_bench(benchmark::State& state, int channels) {
  const auto colors = color::ColorSystem::load();
  const Frame& f = frame();
  const std::vector<float>& source = channels == 4 ? f.rgba : f.rgb;
  std::vector<float> pixels = source;
  colors.convert(pixels.data(), f.width, f.height, channels, "ARRI LogC3 (EI800)", "ACEScg");
  for (auto _ : state) {
    state.PauseTiming();
    pixels = source;
    state.ResumeTiming();
    colors.convert(pixels.data(), f.width, f.height, channels, "ARRI LogC3 (EI800)", "ACEScg");
    benchmark::DoNotOptimize(pixels.data());
  }
  state.SetItemsProcessed(state.iterations() * f.width * f.height);
}

void BM_LogC3ToAcesCgRgba(benchmark::State& state) {
  convert_bench(state, 4);
}
void BM_LogC3ToAcesCgRgb(benchmark::State& state) {
  convert_bench(state, 3);
}

BENCHMARK(BM_LogC3ToAcesCgRgba)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_LogC3ToAcesCgRgb)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
