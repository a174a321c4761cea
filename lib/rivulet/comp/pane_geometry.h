/// @file pane_geometry.h
/// @brief Where the pane sits in front of the camera (DESIGN.md "Compositing" step 2, "Units and
/// coordinates"): a pinhole camera at (cx, cy, D) looking down -z, the glass's near face at z = 0
/// and its far face at z = -thickness. By default the pane's width spans the frame width, so
/// D = pane width x focal / filmback. Pixel coordinates are continuous, relative to the display
/// window's origin, with the centre of pixel (i, j) at (i + 0.5, j + 0.5) and j = 0 at the top.
#pragma once

#include <optional>
#include <string>

#include <Imath/ImathVec.h>

#include "rivulet/comp/optics/optics.h"
#include "rivulet/field/aov_frame.h"

namespace rivulet::comp {

using Vec2 = Imath::V2d;

/// How a pane whose aspect differs from the frame's is fitted: `none` allows at most 1 %
/// difference (then the pane is stretched onto the frame).
enum class FitMode { None, Width, Height, Stretch };

/// "width"/"height"/"stretch"; ValueError otherwise.
FitMode parse_fit_mode(const std::string& text);

struct CameraSpec {
  double focal_mm = 35.0;
  double filmback_mm = 36.0;      ///< film back width
  std::optional<double> fstop;    ///< no defocus when empty
  std::optional<double> focus_m;  ///< focus distance; the scene distance when empty
};

struct GlassSpec {
  double pane_width_m = 0, pane_height_m = 0;
  double thickness_m = 0.005;
  sim::DropsSide side = sim::DropsSide::Far;
};

class PaneGeometry {
 public:
  /// Places the pane for a frame of `width`x`height` pixels. Throws ValueError when the aspects
  /// differ by more than 1 % and fit is `none`, or for non-positive sizes.
  PaneGeometry(int width, int height, const GlassSpec& glass, const CameraSpec& camera,
               FitMode fit = FitMode::None);

  int width() const { return width_; }
  int height() const { return height_; }
  const GlassSpec& glass() const { return glass_; }
  const CameraSpec& camera() const { return camera_; }
  /// Camera-to-near-face distance D (metres).
  double pane_distance_m() const { return camera_pos_.z; }
  const Vec3& camera_position() const { return camera_pos_; }

  /// Pane point (x, y) on the near face under pixel coordinate (px, py).
  Vec2 pixel_to_pane(double px, double py) const {
    return {x0_m_ + px * sx_m_, y0_m_ - py * sy_m_};
  }
  Vec2 pane_to_pixel(double x_m, double y_m) const {
    return {(x_m - x0_m_) / sx_m_, (y0_m_ - y_m) / sy_m_};
  }
  /// Unit camera ray through pixel coordinate (px, py).
  Vec3 ray_direction(double px, double py) const;
  /// Pixel coordinate where world point `p` (in front of the camera, z < D) appears.
  Vec2 project(const Vec3& p) const;
  /// Circle of confusion diameter in pixels of something at `distance_m` from the camera when
  /// focused at `focus_m` (thin lens); 0 without an f-stop.
  double coc_px(double distance_m, double focus_m) const;

 private:
  int width_, height_;
  GlassSpec glass_;
  CameraSpec camera_;
  double sx_m_ = 0, sy_m_ = 0;  ///< metres per pixel on the near face
  double x0_m_ = 0, y0_m_ = 0;  ///< pane point of the display window's top-left corner
  Vec3 camera_pos_{0, 0, 0};
};

}  // namespace rivulet::comp
