/// @file aov_header.h
/// @brief The metadata every AOV EXR carries (DESIGN.md "Per-frame outputs"): enough for
/// `rivulet comp` to place the pane without the sim config. Attribute names are in
/// docs/aov-spec.md; the VDB writer stores the same values as grid metadata.
#pragma once

#include <string>

#include "rivulet/field/aov_frame.h"

namespace rivulet::io {

struct AovHeader {
  int frame = 0;             ///< rivulet/frame
  double fps = 24;           ///< framesPerSecond (standard attribute, a Rational)
  double pane_width_m = 0;   ///< rivulet/paneSize.x
  double pane_height_m = 0;  ///< rivulet/paneSize.y
  sim::DropsSide drops_side = sim::DropsSide::Far;  ///< rivulet/dropsSide: "far" | "near"
  double glass_thickness_m = 0;                     ///< rivulet/glassThickness
  std::string version;                              ///< rivulet/version
  std::string config_hash;                          ///< rivulet/configHash
  std::string command_line;                         ///< rivulet/commandLine
};

inline constexpr const char* kAttrFrame = "rivulet/frame";
inline constexpr const char* kAttrPaneSize = "rivulet/paneSize";
inline constexpr const char* kAttrDropsSide = "rivulet/dropsSide";
inline constexpr const char* kAttrGlassThickness = "rivulet/glassThickness";
inline constexpr const char* kAttrVersion = "rivulet/version";
inline constexpr const char* kAttrConfigHash = "rivulet/configHash";
inline constexpr const char* kAttrCommandLine = "rivulet/commandLine";

}  // namespace rivulet::io
