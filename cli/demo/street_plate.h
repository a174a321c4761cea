/// @file street_plate.h
/// @brief The demo's procedural plate: a night street seen through a window, in scene-linear
/// ACEScg. Out-of-focus street lights, car lights and signs as bokeh discs (warm and cold, the
/// brightest well above 1, as a real HDR plate has them), lit building windows, a dark sky
/// gradient, wet-street reflections, and a slow camera drift so that the refraction through the
/// drops changes from frame to frame. Everything is a pure function of (seed, frame, pixel):
/// the scene is laid out in cells of the world's x axis, each cell's contents drawn from the
/// counter-based RNG (core/rng.h), so the street never ends and any frame can be rendered alone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rivulet::cli {

/// What to render.
struct StreetPlateSpec {
  int width = 1280;  ///< pixels
  int height = 720;  ///< pixels
  std::uint64_t seed = 1;
  /// Camera drift in pixels per frame (x to the right, y down): the picture moves the other
  /// way, so pixel (i, j) of frame f+1 shows what pixel (i + dx, j + dy) of frame f showed.
  double drift_x_px = 2.0;
  double drift_y_px = 0.0;
  std::int64_t first_frame = 1;  ///< the frame at which the drift offset is zero
};

/// A rendered frame: RGB floats, interleaved, row-major, top row first (as EXR stores it).
struct PlateImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;
  float* pixel(int i, int j) { return rgb.data() + 3 * (static_cast<std::size_t>(j) * width + i); }
  const float* pixel(int i, int j) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(j) * width + i);
  }
};

/// A bokeh disc in world units (plate heights, v down from the top of the frame at zero drift).
struct BokehLight {
  double u = 0;
  double v = 0;
  double radius = 0;         ///< of the disc
  double stretch_v = 1;      ///< vertical elongation (reflections on the wet street)
  double softness = 0.05;    ///< width of the soft edge, as a fraction of the radius
  float rgb[3] = {0, 0, 0};  ///< radiance at the disc's centre, ACEScg
};

/// The street: layout from the seed, frames on demand.
class StreetPlate {
 public:
  /// Throws ValueError for a size outside 16..16384 pixels.
  explicit StreetPlate(const StreetPlateSpec& spec);

  const StreetPlateSpec& spec() const { return spec_; }
  /// Drift offset of `frame` in pixels (dx, dy), relative to `first_frame`.
  double offset_x_px(std::int64_t frame) const;
  double offset_y_px(std::int64_t frame) const;
  /// Renders `frame` (rows in parallel with TBB). Pure: same spec and frame, same floats.
  PlateImage render(std::int64_t frame) const;
  /// The lights whose discs can touch the world u range [u0, u1], in a fixed order (by cell,
  /// then by index within the cell) that does not depend on the range asked for.
  std::vector<BokehLight> lights_between(double u0, double u1) const;

 private:
  StreetPlateSpec spec_;
};

/// Writes `image` as an OpenEXR file (half-float R, G, B, ZIP compression) atomically through
/// io's picture writer (io/exr_image_writer.h), recording
/// its colour space: the `chromaticities` attribute (ACES AP1 primaries, ACES white point) and
/// the string attribute `oiio:ColorSpace` = "ACEScg", plus `framesPerSecond` and
/// `rivulet/frame`. Throws IoError naming the path when it cannot be written.
void write_plate_exr(const std::string& path, const PlateImage& image, std::int64_t frame,
                     double fps = 24.0);

/// Name of the colour space the plate is in (the `--plate-colorspace` to give `rivulet comp`).
inline constexpr const char* kStreetPlateColorspace = "ACEScg";
/// CIE xy of its red, green, blue primaries and white, as written to `chromaticities`: ACES AP1
/// with the ACES white point (SMPTE ST 2065-1, Academy S-2014-004).
inline constexpr float kStreetPlateChromaticities[8] = {0.713f, 0.293f, 0.165f,   0.830f,
                                                        0.128f, 0.044f, 0.32168f, 0.33767f};

}  // namespace rivulet::cli
