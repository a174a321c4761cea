// Shared helpers of the colour tests: the project config in the source tree.
#pragma once

#include <string>

#include "rivulet/color/color_system.h"

namespace rivulet::color::testing {

inline std::string project_config_path() {
  return std::string(RIVULET_SOURCE_DIR) + "/config/ocio/config.ocio";
}

inline const ColorSystem& project_colors() {
  static const ColorSystem colors = ColorSystem::load_file(project_config_path());
  return colors;
}

}  // namespace rivulet::color::testing
