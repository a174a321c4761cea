// One frame of the comp in the working space (DESIGN.md "Compositing" steps 4-8), as a loop
// over bands of rows: trace the band's wet pixels, then per pixel shade the background (film,
// fog), the drop (footprint, plate seen, reflection, tint) and lay it into the beauty and the
// layers; defocus last. See compositor.h.
#include "rivulet/comp/compositor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/enumerable_thread_specific.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_reduce.h>

#include "rivulet/comp/image/defocus.h"
#include "rivulet/comp/image/fbm_noise.h"
#include "rivulet/comp/image/mip_pyramid.h"
#include "rivulet/comp/image/motion_blur.h"
#include "rivulet/comp/water_film.h"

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

// What every pixel of the frame shares: the inputs, the windows and the images written, laid
// out before the band loop.
struct Frame {
  Frame(const io::Plate& plate, const WaterField& water, const PaneGeometry& geometry,
        const DropOptics& optics, const LookSettings& look, const LayerSet& layers,
        const Homography* pin, CompResult& result, io::Plate& drops_buf);

  const io::Plate& plate;
  const PaneGeometry& geometry;
  const DropOptics& optics;
  const LookSettings& look;
  const LayerSet& layers;
  CompResult& result;
  io::Plate& drops_buf;                        // the drops layer, and the drops to defocus
  io::PixelBox disp, wet, out_win, shade_win;  // shade_win: pixels that take the general path
  Homography to_virtual;
  const Homography* pin;
  double film_px_per_radian = 0;
  double coc_px = 0;
  bool fog = false;
  bool late_drops = false;  // drops go to drops_buf, blurred (defocus, shutter), laid over last
  std::unique_ptr<MipPyramid> mip;
  std::array<float, 4> mean{0, 0, 0, 0};
  double fog_blur_px = 0, inv_w = 0, inv_h = 0;
};

Frame::Frame(const io::Plate& plate_, const WaterField& water, const PaneGeometry& geometry_,
             const DropOptics& optics_, const LookSettings& look_, const LayerSet& layers_,
             const Homography* pin_, CompResult& result_, io::Plate& drops_buf_)
    : plate(plate_),
      geometry(geometry_),
      optics(optics_),
      look(look_),
      layers(layers_),
      result(result_),
      drops_buf(drops_buf_),
      disp(plate_.display_window),
      pin(pin_) {
  coc_px = look.defocus ? geometry.coc_px(geometry.pane_distance_m(), look.focus_m) : 0.0;
  if (coc_px < 1.0) coc_px = 0.0;
  const double streak_px = look.shutter > 0 && look.motion
                               ? look.shutter * look.motion->max_abs_px() * 2.0 *
                                     box_width(plate.display_window) /
                                     std::max(1, look.motion->width)
                               : 0.0;
  const double margin = glass_shift_px(geometry) + 2.0 + coc_px + streak_px;
  wet = wet_window(water, geometry, disp, margin, pin);
  to_virtual = pin ? pin->inverse() : Homography();
  film_px_per_radian = comp::film_px_per_radian(geometry, look.plate_distance_m);
  fog = look.fog > 0;
  out_win = united(plate.data_window, wet);
  if (fog) out_win = united(out_win, disp);
  shade_win = fog ? disp : wet;
  late_drops = (coc_px > 0 || streak_px > 0) && !wet.empty();
  result.coc_px = coc_px;
  result.beauty = blank_image(disp, out_win);
  if (layers.drops || late_drops) drops_buf = blank_image(disp, out_win);
  if (layers.trails) result.trails = blank_image(disp, out_win);
  if (layers.stmap)
    result.stmap.assign(static_cast<std::size_t>(box_width(out_win)) * box_height(out_win) * 2,
                        0.0f);
  if (!shade_win.empty()) mip = std::make_unique<MipPyramid>(plate);
  if (fog) mean = plate_mean(plate);
  fog_blur_px = box_width(disp) / 48.0;
  inv_w = 1.0 / box_width(disp);
  inv_h = 1.0 / box_height(disp);
}

// The traces of one band: rows y0-1 .. y1+1 over the wet columns (+1 each side), so that every
// wet pixel of the band has its four neighbours for its footprint.
class BandTrace {
 public:
  BandTrace(const Frame& f, int y0, int y1, std::vector<DropSample>& buffer)
      : x0_(f.wet.min_x - 1),
        y0_(y0 - 1),
        width_(f.wet.empty() ? 0 : f.wet.max_x - x0_ + 2),
        traced_(buffer) {
    if (f.wet.empty() || y1 < f.wet.min_y - 1 || y0 > f.wet.max_y + 1) {
      traced_.clear();
      return;
    }
    const int y_end = y1 + 1, x_end = f.wet.max_x + 1;
    // Every entry is assigned below, so the buffer of the band before is reused as it is.
    traced_.resize(static_cast<std::size_t>(width_) * (y_end - y0_ + 1));
    for (int y = y0_; y <= y_end; ++y) {
      for (int x = x0_; x <= x_end; ++x) {
        DropSample& s = traced_[static_cast<std::size_t>(y - y0_) * width_ + (x - x0_)];
        const double px = x - f.disp.min_x + 0.5, py = y - f.disp.min_y + 0.5;
        if (contains(f.wet, x, y)) {
          s = f.optics.trace(px, py);
        } else {
          s = DropSample{};
          s.sample_px = Vec2(px, py);
        }
      }
    }
  }
  bool empty() const { return traced_.empty(); }
  const DropSample& at(int x, int y) const {
    return traced_[static_cast<std::size_t>(y - y0_) * width_ + (x - x0_)];
  }

 private:
  int x0_, y0_, width_;
  std::vector<DropSample>& traced_;
};

// The plate seen through the glass beside the drops: through the wet film (water_film.h: its
// refraction, scatter and soft blur, and the optional fBm ripple) and the fog the water clears.
// `film_px` is where the film makes the pixel look. With a corner pin the film's shift is
// worked out in the pane's frame and mapped onto the plate.
std::array<float, 4> shade_background(const Frame& f, const WaterTexel& w, const float* base, int x,
                                      int y, Vec2& film_px) {
  std::array<float, 4> bg{base[0], base[1], base[2], base[3]};
  const LookSettings& look = f.look;
  if (w.wetness > 0 &&
      (look.film_strength > 0 || look.film_blur_px > 0 || look.film_distort_px > 0)) {
    const Vec2 v = f.pin ? f.to_virtual.apply(film_px) : film_px;
    Vec2 shift = film_shift_px(w, f.film_px_per_radian, look.film_strength);
    if (look.film_distort_px > 0) {
      const Vec2 pane = f.geometry.pixel_to_pane(v.x, v.y);
      const Imath::V2f n = fbm2(pane.x / kFilmNoiseCellM, pane.y / kFilmNoiseCellM, 17);
      shift += Vec2(n.x, -n.y) * (look.film_distort_px * w.wetness);
    }
    film_px = f.pin ? f.pin->apply(v + shift) : v + shift;
    bg = f.mip->filtered(film_px.x + f.disp.min_x, film_px.y + f.disp.min_y,
                         1.0 + look.film_blur_px * w.wetness);
    const float t = film_transmittance(w.wetness, look.film_strength);
    for (int k = 0; k < 3; ++k) bg[k] *= t;
  }
  if (f.fog) {
    const float fog =
        static_cast<float>(look.fog) * (1.0f - std::min(1.0f, w.coverage + w.wetness));
    if (fog > 0) {
      const Rgba haze = f.mip->filtered(x + 0.5, y + 0.5, f.fog_blur_px);
      for (int k = 0; k < 4; ++k) {
        const float fc = haze[k] * (1 - kFogScatter) + f.mean[k] * kFogScatter;
        bg[k] = bg[k] * (1 - fog) + fc * fog;
      }
    }
  }
  bg[3] = std::max(bg[3], base[3]);  // film and fog blur in no transparency from off the plate
  return bg;
}

// Width of the plate area a wet pixel sees, in pixels: the spread of its neighbours' samples.
double footprint_px(const BandTrace& trace, int x, int y, const DropSample& s) {
  double fp = 1.0;
  for (const auto& [dx, dy] :
       {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
    const DropSample& nb = trace.at(x + dx, y + dy);
    if (nb.wet) {
      fp = std::max(fp, std::max(std::abs(nb.sample_px.x - s.sample_px.x),
                                 std::abs(nb.sample_px.y - s.sample_px.y)));
    }
  }
  return std::min(fp, kMaxFootprintPx);
}

// The drop's colour (not yet weighted by coverage): the plate where the ray lands, filtered over
// the footprint, through the water's tint, plus the reflected environment and the highlight.
std::array<float, 4> shade_drop(const Frame& f, const DropSample& s, const float* base, double fp) {
  const LookSettings& look = f.look;
  const Rgba seen = s.transmittance > 0 ? f.mip->filtered(s.sample_px.x + f.disp.min_x,
                                                          s.sample_px.y + f.disp.min_y, fp)
                                        : Rgba{0, 0, 0, base[3]};
  const std::array<float, 3> env_rgb =
      look.environment ? look.environment->lookup(s.reflected) : look.environment_rgb;
  std::array<float, 4> c;
  for (int k = 0; k < 3; ++k) {
    float tint = 1.0f;
    if (look.tint) tint = std::pow((*look.tint)[static_cast<std::size_t>(k)], s.thickness_m * 1e3f);
    c[k] = finite_or_zero(seen[k] * s.transmittance * tint + s.reflectance * env_rgb[k] +
                          s.highlight * static_cast<float>(look.highlight_intensity));
  }
  // Water on the glass is as opaque as the plate behind it: an opaque plate stays opaque even
  // where the drop sees (or filters in) pixels beyond the plate's data window.
  c[3] = std::max(finite_or_zero(s.transmittance > 0 ? seen[3] : base[3]), base[3]);
  return c;
}

// Lays the drop of coverage `a` and colour `c` over the background into the beauty, and into
// the drops and trails layers. With defocus the drops go to drops_buf alone, to be blurred and
// laid over the beauty after the band loop (the beauty keeps the drop's alpha now).
void layer_drop(const Frame& f, int x, int y, float a, float trail, const std::array<float, 4>& c,
                const std::array<float, 4>& bg) {
  float* out = f.result.beauty.pixel(x, y);
  if (f.late_drops) {
    float* d = f.drops_buf.pixel(x, y);
    for (int k = 0; k < 3; ++k) d[k] = a * c[k];
    d[3] = a;
    for (int k = 0; k < 4; ++k) out[k] = bg[k];
    out[3] = bg[3] * (1 - a) + a * c[3];
  } else {
    for (int k = 0; k < 4; ++k) out[k] = a * c[k] + (1 - a) * bg[k];
    if (f.layers.drops) {
      float* d = f.drops_buf.pixel(x, y);
      for (int k = 0; k < 3; ++k) d[k] = a * c[k];
      d[3] = a;
    }
  }
  if (f.layers.trails) {
    float* t = f.result.trails.pixel(x, y);
    const float ta = a * trail;
    for (int k = 0; k < 3; ++k) t[k] = ta * c[k];
    t[3] = ta;
  }
}

// Writes the STMap entry: where pixel coordinate p looks, in Nuke's s, t (from the bottom-left).
void set_stmap(const Frame& f, float* st, const Vec2& p) {
  st[0] = static_cast<float>(p.x * f.inv_w);
  st[1] = static_cast<float>(1.0 - p.y * f.inv_h);
}

// Shades pixel (x, y); returns whether it has water.
bool shade_pixel(const Frame& f, const BandTrace& trace, int x, int y) {
  static const float kZero[4] = {0, 0, 0, 0};
  const float* base = contains(f.plate.data_window, x, y) ? f.plate.pixel(x, y) : kZero;
  float* out = f.result.beauty.pixel(x, y);
  const double px = x - f.disp.min_x + 0.5, py = y - f.disp.min_y + 0.5;
  float* st = f.layers.stmap
                  ? f.result.stmap.data() +
                        (static_cast<std::size_t>(y - f.out_win.min_y) * box_width(f.out_win) +
                         (x - f.out_win.min_x)) *
                            2
                  : nullptr;
  if (st) set_stmap(f, st, Vec2(px, py));
  if (!contains(f.shade_win, x, y)) {
    std::copy(base, base + 4, out);
    return false;
  }
  DropSample none;
  none.sample_px = Vec2(px, py);
  const DropSample& s = contains(f.wet, x, y) && !trace.empty() ? trace.at(x, y) : none;
  Vec2 film_px(px, py);
  const std::array<float, 4> bg = shade_background(f, s.water, base, x, y, film_px);
  if (st) set_stmap(f, st, film_px);
  const float a = s.water.coverage;
  if (!(a > 0)) {
    std::copy(bg.begin(), bg.end(), out);
    if (f.late_drops) std::fill(f.drops_buf.pixel(x, y), f.drops_buf.pixel(x, y) + 4, 0.0f);
    return false;
  }
  const std::array<float, 4> c = shade_drop(f, s, base, footprint_px(trace, x, y, s));
  if (st && a >= 0.5f) {
    // Where no light gets through (total internal reflection) the map points outside the
    // image, which STMap tools read as black: the dark rim.
    if (s.transmittance > 0) {
      set_stmap(f, st, s.sample_px);
    } else {
      st[0] = st[1] = -1.0f;
    }
  }
  layer_drop(f, x, y, a, s.water.trail, c, bg);
  return true;
}

// Shades rows y0 .. y1 of the output window; returns the number of wet pixels.
long shade_band(const Frame& f, int y0, int y1, std::vector<DropSample>& buffer) {
  const BandTrace trace(f, y0, y1, buffer);
  long wet = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = f.out_win.min_x; x <= f.out_win.max_x; ++x) wet += shade_pixel(f, trace, x, y);
  }
  return wet;
}

// Blurs the drops along their motion over the shutter and by the circle of confusion (the
// trails too, which do not move), and lays them over the beauty.
void lay_blurred_drops(const Frame& f, const PlateMotion* motion) {
  if (motion) motion_blur(f.drops_buf, *motion, f.look.shutter);
  if (f.coc_px > 0) {
    defocus_blur(f.drops_buf, f.coc_px);
    if (f.layers.trails) defocus_blur(f.result.trails, f.coc_px);
  }
  tbb::parallel_for(f.out_win.min_y, f.out_win.max_y + 1, [&](int y) {
    for (int x = f.out_win.min_x; x <= f.out_win.max_x; ++x) {
      const float* d = f.drops_buf.pixel(x, y);
      float* out = f.result.beauty.pixel(x, y);
      for (int k = 0; k < 3; ++k) out[k] = d[k] + (1 - d[3]) * out[k];
    }
  });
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
  io::Plate drops_buf;
  const Frame f(plate, water, geometry, optics, look, layers, pin, result, drops_buf);
  std::atomic<long> wet_pixels{0};
  const int bands = (box_height(f.out_win) + kBandRows - 1) / kBandRows;
  tbb::enumerable_thread_specific<std::vector<DropSample>> band_buffers;
  tbb::parallel_for(0, bands, [&](int band) {
    const int y0 = f.out_win.min_y + band * kBandRows;
    const int y1 = std::min(f.out_win.max_y, y0 + kBandRows - 1);
    wet_pixels += shade_band(f, y0, y1, band_buffers.local());
  });
  result.wet_pixels = wet_pixels.load();
  PlateMotion motion;
  const bool blur = look.shutter > 0 && f.late_drops;
  if (look.motion && (blur || layers.motion)) {
    motion = plate_motion(*look.motion, geometry, f.disp, f.out_win, pin);
  }
  if (f.late_drops) lay_blurred_drops(f, blur ? &motion : nullptr);
  if (layers.motion) {
    motion.vectors.resize(static_cast<std::size_t>(box_width(f.out_win)) * box_height(f.out_win) *
                          PlateMotion::kFloats);
    result.motion = std::move(motion.vectors);
  }
  if (layers.drops) result.drops = std::move(drops_buf);
  return result;
}

}  // namespace rivulet::comp
