/// @file plate_camera.h
/// @brief The camera facts a plate's metadata may carry (DESIGN.md "Compositing" step 2: the pane
/// distance follows from the focal length and the filmback): OpenEXR's standard attributes
/// (ImfStandardAttributes.h) and the names common tools write, read from Plate::metadata.
#pragma once

#include <optional>

#include "rivulet/io/plate.h"

namespace rivulet::io {

/// What the plate says about its camera; each empty when no attribute gives a positive value.
struct PlateCamera {
  /// The first positive of pinholeFocalLength, effectiveFocalLength, nominalFocalLength,
  /// lensFocalLength, focalLength (float attributes, mm).
  std::optional<double> focal_mm;
  /// The width of sensorOverallDimensions (a V2f, mm) when that attribute exists, else the
  /// first positive of filmbackWidth, sensorWidth (floats, mm).
  std::optional<double> filmback_mm;
  /// `focus` (float, metres).
  std::optional<double> focus_m;
};

PlateCamera plate_camera(const Plate& plate);

}  // namespace rivulet::io
