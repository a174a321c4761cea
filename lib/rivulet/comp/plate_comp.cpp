// One frame of the comp on a plate in memory, in run_comp_job's order. See plate_comp.h.
#include "rivulet/comp/plate_comp.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/comp/optics/raytrace_optics.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {

std::vector<int> trail_history(int frame, const TrailOptions& trails,
                               const std::vector<int>& aov_frames_on_disk) {
  std::vector<int> out;
  const int first_on_disk = aov_frames_on_disk.empty() ? frame : aov_frames_on_disk.front();
  for (int f = frame - std::max(1, trails.frames) + 1; f < frame; ++f) {
    if (f >= first_on_disk) out.push_back(f);
  }
  out.push_back(frame);
  return out;
}

io::AovImage read_shading_aovs(const std::string& path, bool current) {
  std::vector<field::AovChannel> channels = {field::AovChannel::Mask, field::AovChannel::Thickness,
                                             field::AovChannel::NormalX, field::AovChannel::NormalY,
                                             field::AovChannel::NormalZ};
  if (current) channels.push_back(field::AovChannel::Wetness);
  return io::read_aov_exr(path, channels);
}

WaterField frame_water(const std::vector<const io::AovImage*>& history,
                       const PlateCompSettings& settings, const std::string& aov_path) {
  if (history.empty()) throw UsageError("frame_water: no AOV frame given");
  const io::AovImage& current = *history.back();
  const io::AovHeader& header = current.header;
  if (settings.drops_side && *settings.drops_side != header.drops_side) {
    throw ValueError(fmt::format("drops side {} differs from '{}' (rivulet/dropsSide = {})",
                                 sim::drops_side_name(*settings.drops_side), aov_path,
                                 sim::drops_side_name(header.drops_side)));
  }
  if (settings.glass_thickness_mm &&
      std::abs(*settings.glass_thickness_mm * 1e-3 - header.glass_thickness_m) > 1e-9) {
    throw ValueError(
        fmt::format("glass thickness {} mm differs from '{}' (rivulet/glassThickness = {} mm)",
                    *settings.glass_thickness_mm, aov_path, header.glass_thickness_m * 1e3));
  }
  std::vector<const field::AovFrame*> earlier;
  for (std::size_t i = 0; i + 1 < history.size(); ++i) earlier.push_back(&history[i]->frame);
  field::AovFrame planes = current.frame;  // blend_water takes the planes over
  return blend_water(std::move(planes), earlier, settings.trails, header.pane_width_m,
                     header.pane_height_m);
}

std::shared_ptr<DropletMesh> droplet_mesh_for(const openvdb::FloatGrid& droplets,
                                              const io::AovHeader& header) {
  const double face = header.drops_side == sim::DropsSide::Far ? -header.glass_thickness_m : 0.0;
  return std::make_shared<DropletMesh>(droplets, face);
}

CompResult composite_plate(const io::Plate& plate, const WaterField& water,
                           const io::AovHeader& header, const PlateCompSettings& settings,
                           std::shared_ptr<DropletMesh> mesh) {
  GlassSpec glass;
  glass.pane_width_m = header.pane_width_m;
  glass.pane_height_m = header.pane_height_m;
  glass.thickness_m = header.glass_thickness_m;
  glass.side = header.drops_side;
  const io::PixelBox& disp = plate.display_window;
  const PaneGeometry geometry(static_cast<int>(disp.width()), static_cast<int>(disp.height()),
                              glass, settings.camera, settings.fit);
  const OpticsContext context{geometry, water, settings.optics};
  std::unique_ptr<DropOptics> optics;
  if (settings.mode == CompMode::Raytrace) {
    if (!mesh) throw UsageError("raytrace needs the droplets level set of the frame (a VDB)");
    optics = std::make_unique<RaytraceOptics>(context, std::move(mesh), settings.max_bounces);
  } else {
    optics = make_drop_optics(settings.mode, context);
  }
  LookSettings look = settings.look;
  look.focus_m = geometry.camera().focus_m.value_or(settings.optics.plate_distance_m);
  return composite_frame(plate, water, geometry, *optics, look, settings.layers);
}

void apply_holdout(CompResult& result, const io::Plate& plate, const io::Plate& holdout,
                   const LayerSet& layers) {
  const io::PixelBox& win = result.beauty.data_window;
  const io::PixelBox& disp = result.beauty.display_window;
  const double inv_w = 1.0 / box_width(disp), inv_h = 1.0 / box_height(disp);
  for (int y = win.min_y; y <= win.max_y; ++y) {
    for (int x = win.min_x; x <= win.max_x; ++x) {
      const float a = contains(holdout.data_window, x, y) ? holdout.pixel(x, y)[3] : 0.0f;
      if (a == 0.0f) continue;
      static const float kZero[4] = {0, 0, 0, 0};
      const float* base = contains(plate.data_window, x, y) ? plate.pixel(x, y) : kZero;
      float* out = result.beauty.pixel(x, y);
      for (int k = 0; k < 4; ++k) out[k] = a * base[k] + (1 - a) * out[k];
      if (layers.drops && contains(result.drops.data_window, x, y)) {
        for (int k = 0; k < 4; ++k) result.drops.pixel(x, y)[k] *= 1 - a;
      }
      if (layers.trails && contains(result.trails.data_window, x, y)) {
        for (int k = 0; k < 4; ++k) result.trails.pixel(x, y)[k] *= 1 - a;
      }
      if (layers.stmap) {
        float* st =
            result.stmap.data() +
            (static_cast<std::size_t>(y - win.min_y) * box_width(win) + (x - win.min_x)) * 2;
        const double s = (x - disp.min_x + 0.5) * inv_w, t = 1.0 - (y - disp.min_y + 0.5) * inv_h;
        st[0] = static_cast<float>(a * s + (1 - a) * st[0]);
        st[1] = static_cast<float>(a * t + (1 - a) * st[1]);
      }
    }
  }
}

CompResult composite_plate_in(io::Plate plate, const color::ColorSystem& colors,
                              const std::string& plate_colorspace, ColorTarget target,
                              const WaterField& water, const io::AovHeader& header,
                              const PlateCompSettings& settings, std::shared_ptr<DropletMesh> mesh,
                              const io::Plate* holdout) {
  colors.require_colorspace(plate_colorspace);
  if (target.display.empty() && target.colorspace.empty()) target.colorspace = plate_colorspace;
  if (!target.display.empty()) {
    colors.require_display_view(target.display, target.view);
  } else {
    colors.require_colorspace(target.colorspace);
  }
  const std::string working = colors.scene_linear();
  const bool premultiplied = plate.has_alpha && plate.premultiplied;
  convert_premultiplied(plate, premultiplied, colors, plate_colorspace,
                        ColorTarget{working, "", ""});
  if (plate.has_alpha && !plate.premultiplied) {
    for (std::size_t i = 0; i < plate.rgba.size(); i += 4) {
      for (int k = 0; k < 3; ++k) plate.rgba[i + k] *= plate.rgba[i + 3];
    }
    plate.premultiplied = true;
  }
  CompResult result = composite_plate(plate, water, header, settings, std::move(mesh));
  if (holdout) apply_holdout(result, plate, *holdout, settings.layers);
  convert_premultiplied(result.beauty, true, colors, working, target);
  if (settings.layers.drops) convert_premultiplied(result.drops, true, colors, working, target);
  if (settings.layers.trails) convert_premultiplied(result.trails, true, colors, working, target);
  return result;
}

}  // namespace rivulet::comp
