// One frame of the comp in the working space (DESIGN.md "Compositing" steps 4-8). See
// compositor.h.
#include "rivulet/comp/compositor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include "rivulet/comp/defocus.h"
#include "rivulet/comp/fbm_noise.h"
#include "rivulet/comp/mip_pyramid.h"

namespace rivulet::comp {

namespace {

constexpr int kBandRows = 32;
constexpr double kFilmNoiseCellM = 0.01;
constexpr double kMaxFootprintPx = 512;
constexpr float kFogScatter = 0.5f;

struct TexelBox {
  int i0 = 1 << 30, j0 = 1 << 30, i1 = -1, j1 = -1;
  void add(const TexelBox& o) {
    i0 = std::min(i0, o.i0);
    j0 = std::min(j0, o.j0);
    i1 = std::max(i1, o.i1);
    j1 = std::max(j1, o.j1);
  }
};

// Lateral shift of a ray through the glass at the frame corner, in pixels.
double glass_shift_px(const PaneGeometry& g) {
  const Vec3 d = g.ray_direction(0, 0);
  const double sin_air = std::sqrt(d.x * d.x + d.y * d.y);
  const double sin_glass = sin_air / kIorGlass;
  const double tan_glass = sin_glass / std::sqrt(1 - sin_glass * sin_glass);
  const Vec2 a = g.pixel_to_pane(0, 0), b = g.pixel_to_pane(1, 1);
  const double px_m = std::min(std::abs(b.x - a.x), std::abs(b.y - a.y));
  return g.glass().thickness_m * tan_glass / px_m;
}

inline float finite_or_zero(float v) {
  return std::isfinite(v) ? v : 0.0f;
}

std::array<float, 4> plate_mean(const io::Plate& plate) {
  const int h = box_height(plate.data_window), w = box_width(plate.data_window);
  std::vector<std::array<double, 4>> rows(static_cast<std::size_t>(std::max(0, h)));
  tbb::parallel_for(0, h, [&](int j) {
    std::array<double, 4> s{0, 0, 0, 0};
    const float* p = plate.rgba.data() + static_cast<std::size_t>(j) * w * 4;
    for (int i = 0; i < w * 4; ++i) s[static_cast<std::size_t>(i % 4)] += p[i];
    rows[static_cast<std::size_t>(j)] = s;
  });
  std::array<double, 4> total{0, 0, 0, 0};
  for (const auto& r : rows) {
    for (int k = 0; k < 4; ++k) total[k] += r[k];
  }
  const double n = std::max(1.0, static_cast<double>(w) * h);
  return {static_cast<float>(total[0] / n), static_cast<float>(total[1] / n),
          static_cast<float>(total[2] / n), static_cast<float>(total[3] / n)};
}

}  // namespace

io::PixelBox wet_window(const WaterField& water, const PaneGeometry& geometry,
                        const io::PixelBox& display, double margin_px, const Homography* pin) {
  const TexelBox box = tbb::parallel_reduce(
      tbb::blocked_range<int>(0, water.height()), TexelBox{},
      [&](const tbb::blocked_range<int>& r, TexelBox b) {
        for (int j = r.begin(); j < r.end(); ++j) {
          for (int i = 0; i < water.width(); ++i) {
            if (water.wet(i, j)) b.add({i, j, i, j});
          }
        }
        return b;
      },
      [](TexelBox a, const TexelBox& b) {
        a.add(b);
        return a;
      });
  if (box.i1 < 0) return {};
  const double tw = water.pane_width_m() / water.width();
  const double th = water.pane_height_m() / water.height();
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (int corner = 0; corner < 4; ++corner) {
    const int i = corner % 2 ? box.i1 + 1 : box.i0, j = corner / 2 ? box.j1 + 1 : box.j0;
    Vec2 p = geometry.pane_to_pixel(i * tw, water.pane_height_m() - j * th);
    if (pin) p = pin->apply(p);
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  const double limit = 1e7;  // a pin seen nearly edge-on: the whole frame
  x0 = std::max(x0 - margin_px, -limit);
  y0 = std::max(y0 - margin_px, -limit);
  x1 = std::min(x1 + margin_px, limit);
  y1 = std::min(y1 + margin_px, limit);
  io::PixelBox w{static_cast<int>(std::floor(x0)) + display.min_x,
                 static_cast<int>(std::floor(y0)) + display.min_y,
                 static_cast<int>(std::ceil(x1)) + display.min_x,
                 static_cast<int>(std::ceil(y1)) + display.min_y};
  return intersected(w, display);
}

CompResult composite_frame(const io::Plate& plate, const WaterField& water,
                           const PaneGeometry& geometry, const DropOptics& optics,
                           const LookSettings& look, const LayerSet& layers,
                           const Homography* pin) {
  CompResult result;
  const io::PixelBox& disp = plate.display_window;
  double coc = look.defocus ? geometry.coc_px(geometry.pane_distance_m(), look.focus_m) : 0.0;
  if (coc < 1.0) coc = 0.0;
  result.coc_px = coc;
  const double margin = glass_shift_px(geometry) + 2.0 + coc;
  const io::PixelBox wet = wet_window(water, geometry, disp, margin, pin);
  const Homography to_virtual = pin ? pin->inverse() : Homography();
  const bool fog = look.fog > 0;
  io::PixelBox out_win = united(plate.data_window, wet);
  if (fog) out_win = united(out_win, disp);
  const io::PixelBox shade_win = fog ? disp : wet;  // pixels that take the general path
  result.beauty = blank_image(disp, out_win);
  const bool defocus = coc > 0 && !wet.empty();
  io::Plate drops_buf;
  if (layers.drops || defocus) drops_buf = blank_image(disp, out_win);
  if (layers.trails) result.trails = blank_image(disp, out_win);
  if (layers.stmap)
    result.stmap.assign(static_cast<std::size_t>(box_width(out_win)) * box_height(out_win) * 2,
                        0.0f);

  std::unique_ptr<MipPyramid> mip;
  std::array<float, 4> mean{0, 0, 0, 0};
  if (!shade_win.empty()) mip = std::make_unique<MipPyramid>(plate);
  if (fog) mean = plate_mean(plate);
  const double fog_blur_px = box_width(disp) / 48.0;
  const double inv_w = 1.0 / box_width(disp), inv_h = 1.0 / box_height(disp);
  std::atomic<long> wet_pixels{0};

  const int bands = (box_height(out_win) + kBandRows - 1) / kBandRows;
  tbb::enumerable_thread_specific<std::vector<DropSample>> band_buffers;
  tbb::parallel_for(0, bands, [&](int band) {
    const int y0 = out_win.min_y + band * kBandRows;
    const int y1 = std::min(out_win.max_y, y0 + kBandRows - 1);
    // Trace rows y0-1 .. y1+1 over the wet columns (+1 each side) for footprints.
    const int tx0 = wet.min_x - 1, tx1 = wet.max_x + 1, ty0 = y0 - 1, ty1 = y1 + 1;
    const int tw = wet.empty() ? 0 : tx1 - tx0 + 1;
    std::vector<DropSample>& traced = band_buffers.local();
    traced.clear();
    if (!wet.empty() && !(y1 < wet.min_y - 1 || y0 > wet.max_y + 1)) {
      traced.resize(static_cast<std::size_t>(tw) * (ty1 - ty0 + 1));
      for (int y = ty0; y <= ty1; ++y) {
        for (int x = tx0; x <= tx1; ++x) {
          DropSample& s = traced[static_cast<std::size_t>(y - ty0) * tw + (x - tx0)];
          if (contains(wet, x, y)) {
            s = optics.trace(x - disp.min_x + 0.5, y - disp.min_y + 0.5);
          } else {
            s.sample_px = Vec2(x - disp.min_x + 0.5, y - disp.min_y + 0.5);
          }
        }
      }
    }
    auto trace_at = [&](int x, int y) -> const DropSample& {
      return traced[static_cast<std::size_t>(y - ty0) * tw + (x - tx0)];
    };
    long band_wet = 0;
    static const float kZero[4] = {0, 0, 0, 0};
    for (int y = y0; y <= y1; ++y) {
      for (int x = out_win.min_x; x <= out_win.max_x; ++x) {
        const float* base = contains(plate.data_window, x, y) ? plate.pixel(x, y) : kZero;
        float* out = result.beauty.pixel(x, y);
        const double px = x - disp.min_x + 0.5, py = y - disp.min_y + 0.5;
        float* st = layers.stmap
                        ? result.stmap.data() +
                              (static_cast<std::size_t>(y - out_win.min_y) * box_width(out_win) +
                               (x - out_win.min_x)) *
                                  2
                        : nullptr;
        if (st) {
          st[0] = static_cast<float>(px * inv_w);
          st[1] = static_cast<float>(1.0 - py * inv_h);
        }
        if (!contains(shade_win, x, y)) {
          std::copy(base, base + 4, out);
          continue;
        }
        const bool traced_here = contains(wet, x, y) && !traced.empty();
        DropSample none;
        none.sample_px = Vec2(px, py);
        const DropSample& s = traced_here ? trace_at(x, y) : none;
        const WaterTexel& w = s.water;
        // Background: the plate through the wet film and the fog.
        std::array<float, 4> bg{base[0], base[1], base[2], base[3]};
        Vec2 film_px(px, py);
        if (w.wetness > 0 && (look.film_blur_px > 0 || look.film_distort_px > 0)) {
          const Vec2 v = to_virtual.apply(Vec2(px, py));
          const Vec2 pane = geometry.pixel_to_pane(v.x, v.y);
          const Imath::V2f n = fbm2(pane.x / kFilmNoiseCellM, pane.y / kFilmNoiseCellM, 17);
          film_px += Vec2(n.x, -n.y) * (look.film_distort_px * w.wetness);
          bg = mip->filtered(film_px.x + disp.min_x, film_px.y + disp.min_y,
                             1.0 + look.film_blur_px * w.wetness);
        }
        if (fog) {
          const float f =
              static_cast<float>(look.fog) * (1.0f - std::min(1.0f, w.coverage + w.wetness));
          if (f > 0) {
            const Rgba haze = mip->filtered(x + 0.5, y + 0.5, fog_blur_px);
            for (int k = 0; k < 4; ++k) {
              const float fc = haze[k] * (1 - kFogScatter) + mean[k] * kFogScatter;
              bg[k] = bg[k] * (1 - f) + fc * f;
            }
          }
        }
        if (st) {
          st[0] = static_cast<float>(film_px.x * inv_w);
          st[1] = static_cast<float>(1.0 - film_px.y * inv_h);
        }
        const float a = w.coverage;
        if (!(a > 0)) {
          std::copy(bg.begin(), bg.end(), out);
          if (defocus) std::fill(drops_buf.pixel(x, y), drops_buf.pixel(x, y) + 4, 0.0f);
          continue;
        }
        ++band_wet;
        // The drop: the plate where the ray lands, filtered over the footprint of the pixel.
        double fp = 1.0;
        for (const auto& [dx, dy] :
             {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
          const DropSample& nb = trace_at(x + dx, y + dy);
          if (nb.wet) {
            fp = std::max(fp, std::max(std::abs(nb.sample_px.x - s.sample_px.x),
                                       std::abs(nb.sample_px.y - s.sample_px.y)));
          }
        }
        fp = std::min(fp, kMaxFootprintPx);
        const Rgba seen = s.transmittance > 0 ? mip->filtered(s.sample_px.x + disp.min_x,
                                                              s.sample_px.y + disp.min_y, fp)
                                              : Rgba{0, 0, 0, base[3]};
        const std::array<float, 3> env_rgb =
            look.environment ? look.environment->lookup(s.reflected) : look.environment_rgb;
        float c[4];
        for (int k = 0; k < 3; ++k) {
          float tint = 1.0f;
          if (look.tint)
            tint = std::pow((*look.tint)[static_cast<std::size_t>(k)], s.thickness_m * 1e3f);
          c[k] = finite_or_zero(seen[k] * s.transmittance * tint + s.reflectance * env_rgb[k] +
                                s.highlight * static_cast<float>(look.highlight_intensity));
        }
        c[3] = finite_or_zero(s.transmittance > 0 ? seen[3] : base[3]);
        if (st && a >= 0.5f) {
          // Where no light gets through (total internal reflection) the map points outside the
          // image, which STMap tools read as black: the dark rim.
          const bool dark = !(s.transmittance > 0);
          st[0] = dark ? -1.0f : static_cast<float>(s.sample_px.x * inv_w);
          st[1] = dark ? -1.0f : static_cast<float>(1.0 - s.sample_px.y * inv_h);
        }
        if (defocus) {
          float* d = drops_buf.pixel(x, y);
          for (int k = 0; k < 3; ++k) d[k] = a * c[k];
          d[3] = a;
          // Keep the drop's own alpha for the beauty: stored with the background below.
          for (int k = 0; k < 4; ++k) out[k] = bg[k];
          out[3] = bg[3] * (1 - a) + a * c[3];
        } else {
          for (int k = 0; k < 4; ++k) out[k] = a * c[k] + (1 - a) * bg[k];
          if (layers.drops) {
            float* d = drops_buf.pixel(x, y);
            for (int k = 0; k < 3; ++k) d[k] = a * c[k];
            d[3] = a;
          }
        }
        if (layers.trails) {
          float* t = result.trails.pixel(x, y);
          const float ta = a * w.trail;
          for (int k = 0; k < 3; ++k) t[k] = ta * c[k];
          t[3] = ta;
        }
      }
    }
    wet_pixels += band_wet;
  });
  result.wet_pixels = wet_pixels.load();

  if (defocus) {
    defocus_blur(drops_buf, coc);
    if (layers.trails) defocus_blur(result.trails, coc);
    tbb::parallel_for(out_win.min_y, out_win.max_y + 1, [&](int y) {
      for (int x = out_win.min_x; x <= out_win.max_x; ++x) {
        const float* d = drops_buf.pixel(x, y);
        float* out = result.beauty.pixel(x, y);
        for (int k = 0; k < 3; ++k) out[k] = d[k] + (1 - d[3]) * out[k];
      }
    });
  }
  if (layers.drops) result.drops = std::move(drops_buf);
  return result;
}

}  // namespace rivulet::comp
