/// @file version.h
/// @brief rivulet's own version string.
#pragma once

namespace rivulet {
/// "0.1.0" (from CMake's project version).
inline const char* version() {
  return RIVULET_VERSION;
}
}  // namespace rivulet
