// The demo's procedural night-street plate (see street_plate.h). The look follows what a camera
// focused on rain on a window sees of the street behind it: lights defocused into discs with a
// crisp, slightly brighter rim (the circle of confusion of a lens at a wide aperture), windows
// softened, wet asphalt reflecting the lights as stretched discs.
#include "cli/demo/street_plate.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"
#include "rivulet/core/rng.h"
#include "rivulet/io/exr_image_writer.h"

namespace rivulet::cli {
namespace {

// Scene layout, in plate heights (v down from the top of the frame).
constexpr double kHorizonV = 0.62;
constexpr double kLightCellU = 0.22;
constexpr double kMaxLightReachU = 0.11;  // largest disc radius plus its soft edge
constexpr double kReflectionStretch = 2.2;
constexpr double kReflectionGain = 0.06;
constexpr double kReflectionSoftness = 0.45;

struct Rgb {
  float r, g, b;
};
Rgb operator*(Rgb c, double k) {
  return {static_cast<float>(c.r * k), static_cast<float>(c.g * k), static_cast<float>(c.b * k)};
}

// Light colours, ACEScg, unit peak.
constexpr Rgb kSodium{1.0f, 0.42f, 0.08f};
constexpr Rgb kLedWhite{0.72f, 0.84f, 1.0f};
constexpr Rgb kHeadlight{1.0f, 0.92f, 0.8f};
constexpr Rgb kTaillight{1.0f, 0.03f, 0.01f};
constexpr Rgb kSignColours[] = {
    {1.0f, 0.1f, 0.6f}, {0.1f, 0.75f, 1.0f}, {0.2f, 1.0f, 0.3f}, {1.0f, 0.7f, 0.4f}};
constexpr Rgb kWindowColours[] = {{1.0f, 0.62f, 0.32f}, {0.62f, 0.78f, 1.0f}, {0.35f, 0.5f, 1.0f}};

enum Stream : std::uint32_t { kLights = 1, kFarBuildings = 2, kNearBuildings = 3, kWindows = 4 };

core::Rng cell_rng(std::uint64_t seed, Stream stream, std::int64_t cell) {
  return core::Rng(
      core::RngKey{seed, 0, stream, static_cast<std::uint64_t>(cell), core::RngPurpose::Plate});
}

// One row of buildings: one building per cell, set back from the cell's edges.
struct BuildingLayer {
  Stream stream;
  double cell_u;
  double min_height, max_height;
  Rgb facade;
  double pitch_u, pitch_v;  // window grid
  double window_u, window_v;
  double lit_fraction;
  double min_glow, max_glow;
};

// clang-format off
//                                 stream          cell   height       facade (ACEScg)
//                                 window pitch    window size     lit   glow range
constexpr BuildingLayer kFarLayer{kFarBuildings,  0.22,  0.22, 0.48, {0.022f, 0.026f, 0.04f},
                                  0.028, 0.036,   0.016, 0.02,    0.3,  0.06, 0.4};
constexpr BuildingLayer kNearLayer{kNearBuildings, 0.45, 0.3, 0.6,   {0.035f, 0.03f, 0.028f},
                                   0.06, 0.075,   0.034, 0.044,   0.4,  0.2, 1.6};
// clang-format on

struct Building {
  std::int64_t cell = 0;
  double u0 = 0, u1 = 0, v_top = 0;
};

Building building_in_cell(std::uint64_t seed, const BuildingLayer& layer, std::int64_t cell) {
  core::Rng rng = cell_rng(seed, layer.stream, cell);
  Building b;
  b.cell = cell;
  const double left = static_cast<double>(cell) * layer.cell_u;
  b.u0 = left + rng.uniform(0.0, 0.12) * layer.cell_u;
  b.u1 = left + layer.cell_u - rng.uniform(0.0, 0.12) * layer.cell_u;
  b.v_top = kHorizonV - rng.uniform(layer.min_height, layer.max_height);
  return b;
}

std::vector<Building> buildings_between(std::uint64_t seed, const BuildingLayer& layer, double u0,
                                        double u1) {
  std::vector<Building> out;
  const auto first = static_cast<std::int64_t>(std::floor(u0 / layer.cell_u));
  const auto last = static_cast<std::int64_t>(std::floor(u1 / layer.cell_u));
  for (std::int64_t c = first; c <= last; ++c) out.push_back(building_in_cell(seed, layer, c));
  return out;
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// 1 inside [a, b], 0 outside, with soft edges of half-width s.
double soft_box(double x, double a, double b, double s) {
  return smoothstep(a - s, a + s, x) * (1.0 - smoothstep(b - s, b + s, x));
}

// Radiance of a building's facade and windows at (u, v), and its coverage there.
Rgb shade_building(std::uint64_t seed, const BuildingLayer& layer, const Building& b, double u,
                   double v, double soft) {
  Rgb c = layer.facade;
  const double lu = u - b.u0;
  const double lv = v - b.v_top;
  const auto col = static_cast<std::int64_t>(std::floor(lu / layer.pitch_u));
  const auto row = static_cast<std::int64_t>(std::floor(lv / layer.pitch_v));
  if (col < 0 || row < 0) return c;
  const double cu = lu - (static_cast<double>(col) + 0.5) * layer.pitch_u;
  const double cv = lv - (static_cast<double>(row) + 0.5) * layer.pitch_v;
  if (b.u0 + (static_cast<double>(col) + 1.0) * layer.pitch_u > b.u1) return c;
  const double in = soft_box(cu, -0.5 * layer.window_u, 0.5 * layer.window_u, soft) *
                    soft_box(cv, -0.5 * layer.window_v, 0.5 * layer.window_v, soft);
  if (in <= 0.0) return c;
  core::Rng rng(core::RngKey{seed, row, kWindows,
                             static_cast<std::uint64_t>(b.cell * 4096 + col) * 4 + layer.stream,
                             core::RngPurpose::Plate});
  if (rng.uniform() >= layer.lit_fraction) return c;
  const Rgb tone = kWindowColours[rng.next_u64() % 3];
  const double glow = layer.min_glow * std::pow(layer.max_glow / layer.min_glow, rng.uniform());
  const Rgb w = tone * (glow * in);
  return {c.r + w.r, c.g + w.g, c.b + w.b};
}

Rgb sky(double v) {
  const double t = std::clamp(v / kHorizonV, 0.0, 1.0);
  const double k = t * t;  // city glow near the horizon
  return {static_cast<float>(0.012 + k * 0.07), static_cast<float>(0.014 + k * 0.04),
          static_cast<float>(0.03 + k * 0.012)};
}

Rgb street(double v) {
  const double t = std::clamp((v - kHorizonV) / (1.0 - kHorizonV), 0.0, 1.0);
  return {static_cast<float>(0.05 - 0.025 * t), static_cast<float>(0.042 - 0.02 * t),
          static_cast<float>(0.04 - 0.017 * t)};
}

double log_uniform(core::Rng& rng, double lo, double hi) {
  return lo * std::pow(hi / lo, rng.uniform());
}

void add_light(std::vector<BokehLight>& out, double u, double v, double radius, Rgb colour,
               double ground_v) {
  BokehLight l;
  l.u = u;
  l.v = v;
  l.radius = radius;
  l.rgb[0] = colour.r;
  l.rgb[1] = colour.g;
  l.rgb[2] = colour.b;
  out.push_back(l);
  if (ground_v <= 0.0) return;
  BokehLight r = l;  // the reflection on the wet street
  r.v = ground_v + 0.5 * (ground_v - v);
  r.stretch_v = kReflectionStretch;
  r.softness = kReflectionSoftness;
  for (float& x : r.rgb) x *= static_cast<float>(kReflectionGain);
  out.push_back(r);
}

void lights_in_cell(std::uint64_t seed, std::int64_t cell, std::vector<BokehLight>& out) {
  core::Rng rng = cell_rng(seed, kLights, cell);
  const double left = static_cast<double>(cell) * kLightCellU;
  auto at_u = [&] { return left + rng.uniform(0.0, kLightCellU); };
  if (rng.uniform() < 0.55) {  // a street lamp
    const double u = at_u();
    const double v = rng.uniform(0.28, 0.4);
    const Rgb c = rng.uniform() < 0.6 ? kSodium * log_uniform(rng, 5.0, 14.0)
                                      : kLedWhite * log_uniform(rng, 4.0, 10.0);
    add_light(out, u, v, rng.uniform(0.04, 0.07), c, 0.72);
  }
  if (rng.uniform() < 0.45) {  // a car: a pair of head- or tail-lights
    const double u = at_u();
    const double v = rng.uniform(0.66, 0.7);
    const double radius = rng.uniform(0.022, 0.034);
    const bool coming = rng.uniform() < 0.5;
    const Rgb c =
        coming ? kHeadlight * log_uniform(rng, 6.0, 16.0) : kTaillight * log_uniform(rng, 2.0, 5.0);
    const double spacing = rng.uniform(2.4, 3.2) * radius;
    add_light(out, u, v, radius, c, 0.8);
    add_light(out, u + spacing, v, radius, c, 0.8);
  }
  if (rng.uniform() < 0.7) {  // a shop sign or a lit doorway
    const double u = at_u();
    const Rgb c = kSignColours[rng.next_u64() % 4] * log_uniform(rng, 0.4, 2.5);
    add_light(out, u, rng.uniform(0.5, 0.62), rng.uniform(0.025, 0.05), c, 0.0);
  }
  const int small = 1 + static_cast<int>(rng.next_u64() % 3);
  for (int k = 0; k < small; ++k) {  // far-away small lights
    const double u = at_u();
    const Rgb c = kSignColours[3] * log_uniform(rng, 0.5, 3.0);
    add_light(out, u, rng.uniform(0.52, 0.61), rng.uniform(0.008, 0.014), c, 0.0);
  }
}

// Radiance a bokeh disc adds at distance (du, dv) from its centre: flat with a brighter rim and
// a soft edge about a pixel wide.
double disc_weight(const BokehLight& l, double du, double dv, double pixel) {
  const double dvs = dv / l.stretch_v;
  const double d = std::sqrt(du * du + dvs * dvs);
  const double soft = l.softness * l.radius + pixel;
  if (d >= l.radius + soft) return 0.0;
  const double edge = 1.0 - smoothstep(l.radius - soft, l.radius + soft, d);
  const double q = d / l.radius;
  const double q2 = q * q;
  return edge * (0.85 + 0.35 * q2 * q2 * q2);
}

}  // namespace

StreetPlate::StreetPlate(const StreetPlateSpec& spec) : spec_(spec) {
  if (spec.width < 16 || spec.width > 16384 || spec.height < 16 || spec.height > 16384) {
    throw ValueError(fmt::format("plate size {}x{} is outside 16x16 to 16384x16384 pixels",
                                 spec.width, spec.height));
  }
}

double StreetPlate::offset_x_px(std::int64_t frame) const {
  return spec_.drift_x_px * static_cast<double>(frame - spec_.first_frame);
}

double StreetPlate::offset_y_px(std::int64_t frame) const {
  return spec_.drift_y_px * static_cast<double>(frame - spec_.first_frame);
}

std::vector<BokehLight> StreetPlate::lights_between(double u0, double u1) const {
  std::vector<BokehLight> out;
  const auto first = static_cast<std::int64_t>(std::floor((u0 - kMaxLightReachU) / kLightCellU));
  const auto last = static_cast<std::int64_t>(std::floor((u1 + kMaxLightReachU) / kLightCellU));
  for (std::int64_t c = first; c <= last; ++c) lights_in_cell(spec_.seed, c, out);
  return out;
}

PlateImage StreetPlate::render(std::int64_t frame) const {
  const int w = spec_.width;
  const int h = spec_.height;
  const double scale = 1.0 / h;  // plate heights per pixel
  const double ox = offset_x_px(frame);
  const double oy = offset_y_px(frame);
  const double u_lo = ox * scale;
  const double u_hi = (w + ox) * scale;
  const std::vector<BokehLight> lights = lights_between(u_lo, u_hi);
  const std::vector<Building> far = buildings_between(spec_.seed, kFarLayer, u_lo, u_hi);
  const std::vector<Building> near = buildings_between(spec_.seed, kNearLayer, u_lo, u_hi);
  const double window_soft = 3.5 * scale;  // the street is out of focus

  PlateImage img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0.0f);
  tbb::parallel_for(tbb::blocked_range<int>(0, h), [&](const tbb::blocked_range<int>& rows) {
    for (int j = rows.begin(); j != rows.end(); ++j) {
      const double v = (j + 0.5 + oy) * scale;
      for (int i = 0; i < w; ++i) {
        const double u = (i + 0.5 + ox) * scale;
        Rgb c = v < kHorizonV ? sky(v) : street(v);
        const auto pick = [u, v](const std::vector<Building>& row,
                                 const BuildingLayer& layer) -> const Building* {
          const auto cell = static_cast<std::int64_t>(std::floor(u / layer.cell_u));
          const std::size_t k = static_cast<std::size_t>(cell - row.front().cell);
          if (k >= row.size()) return nullptr;
          const Building& b = row[k];
          return (u >= b.u0 && u < b.u1 && v >= b.v_top && v < kHorizonV) ? &b : nullptr;
        };
        if (const Building* b = pick(near, kNearLayer)) {
          c = shade_building(spec_.seed, kNearLayer, *b, u, v, window_soft);
        } else if (const Building* fb = pick(far, kFarLayer)) {
          c = shade_building(spec_.seed, kFarLayer, *fb, u, v, window_soft);
        }
        float* px = img.pixel(i, j);
        px[0] = c.r;
        px[1] = c.g;
        px[2] = c.b;
      }
      // Each disc adds to the pixels of this row it can reach, in the lights' fixed order, so
      // a pixel's sum does not depend on which lights are in view.
      for (const BokehLight& l : lights) {
        const double reach = l.radius * (1.0 + l.softness) + 2.0 * scale;
        const double dv = (v - l.v) / l.stretch_v;
        if (std::abs(dv) >= reach) continue;
        const double half_width = std::sqrt(reach * reach - dv * dv);
        const int i0 = std::max(0, static_cast<int>(std::floor((l.u - half_width) / scale - ox)));
        const int i1 =
            std::min(w - 1, static_cast<int>(std::ceil((l.u + half_width) / scale - ox)));
        for (int i = i0; i <= i1; ++i) {
          const double u = (i + 0.5 + ox) * scale;
          const double k = disc_weight(l, u - l.u, v - l.v, scale);
          if (k <= 0.0) continue;
          float* px = img.pixel(i, j);
          px[0] += static_cast<float>(k * l.rgb[0]);
          px[1] += static_cast<float>(k * l.rgb[1]);
          px[2] += static_cast<float>(k * l.rgb[2]);
        }
      }
    }
  });
  return img;
}

void write_plate_exr(const std::string& path, const PlateImage& image, std::int64_t frame,
                     double fps) {
  io::ExrImage exr;
  exr.display_window = exr.data_window = {0, 0, image.width - 1, image.height - 1};
  exr.groups.push_back({{"R", "G", "B"}, image.rgb.data(), 3, true});
  io::PlateChromaticities xy;
  std::copy(std::begin(kStreetPlateChromaticities), std::end(kStreetPlateChromaticities),
            xy.begin());
  exr.metadata.chromaticities = xy;
  exr.metadata.fps = fps;
  exr.metadata.strings = {{"oiio:ColorSpace", kStreetPlateColorspace}};
  exr.metadata.ints = {{"rivulet/frame", static_cast<int>(frame)}};
  io::write_exr_image(path, exr);
}

}  // namespace rivulet::cli
