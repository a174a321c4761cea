// Pane placement and the pinhole camera (DESIGN.md "Compositing" step 2). See pane_geometry.h.
#include "rivulet/comp/pane_geometry.h"

#include <cmath>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

FitMode parse_fit_mode(const std::string& text) {
  if (text == "width") return FitMode::Width;
  if (text == "height") return FitMode::Height;
  if (text == "stretch") return FitMode::Stretch;
  throw ValueError(fmt::format("--fit '{}' is not one of: width, height, stretch", text));
}

PaneGeometry::PaneGeometry(int width, int height, const GlassSpec& glass, const CameraSpec& camera,
                           FitMode fit)
    : width_(width), height_(height), glass_(glass), camera_(camera) {
  if (width <= 0 || height <= 0) {
    throw ValueError(fmt::format("frame size {}x{} must be positive", width, height));
  }
  const double pw = glass.pane_width_m, ph = glass.pane_height_m;
  if (!(pw > 0) || !(ph > 0)) {
    throw ValueError(fmt::format("pane size {}x{} m must be positive", pw, ph));
  }
  if (!(camera.focal_mm > 0) || !(camera.filmback_mm > 0)) {
    throw ValueError(fmt::format("focal length {} mm and filmback {} mm must be positive",
                                 camera.focal_mm, camera.filmback_mm));
  }
  const double pane_aspect = pw / ph;
  const double frame_aspect = static_cast<double>(width) / height;
  const double mismatch = std::abs(pane_aspect / frame_aspect - 1.0);
  if (fit == FitMode::None && mismatch > 0.01) {
    throw ValueError(fmt::format(
        "pane {}x{} m (aspect {:.4f}) does not match the frame {}x{} (aspect {:.4f}, {:.1f} % "
        "apart, at most 1 % allowed); give --fit width|height|stretch or --corner-pin",
        pw, ph, pane_aspect, width, height, frame_aspect, mismatch * 100));
  }
  switch (fit) {
    case FitMode::None:
    case FitMode::Stretch:
      sx_m_ = pw / width;
      sy_m_ = ph / height;
      break;
    case FitMode::Width:
      sx_m_ = sy_m_ = pw / width;
      break;
    case FitMode::Height:
      sx_m_ = sy_m_ = ph / height;
      break;
  }
  x0_m_ = 0.5 * pw - 0.5 * width * sx_m_;
  y0_m_ = 0.5 * ph + 0.5 * height * sy_m_;
  const double distance_m = width * sx_m_ * camera.focal_mm / camera.filmback_mm;
  camera_pos_ = Vec3(0.5 * pw, 0.5 * ph, distance_m);
}

Vec3 PaneGeometry::ray_direction(double px, double py) const {
  const Vec2 p = pixel_to_pane(px, py);
  return (Vec3(p.x, p.y, 0.0) - camera_pos_).normalized();
}

Vec2 PaneGeometry::project(const Vec3& p) const {
  const Vec3 d = p - camera_pos_;
  const double s = -camera_pos_.z / d.z;
  return pane_to_pixel(camera_pos_.x + d.x * s, camera_pos_.y + d.y * s);
}

double PaneGeometry::coc_px(double distance_m, double focus_m) const {
  if (!camera_.fstop || !(*camera_.fstop > 0)) return 0.0;
  const double f = camera_.focal_mm * 1e-3;
  const double aperture_m = f / *camera_.fstop;
  if (!(focus_m > f) || !(distance_m > 0)) return 0.0;
  const double coc_m = aperture_m * std::abs(distance_m - focus_m) / distance_m * f / (focus_m - f);
  return coc_m / (camera_.filmback_mm * 1e-3) * width_;
}

}  // namespace rivulet::comp
