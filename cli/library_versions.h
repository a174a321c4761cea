/// @file library_versions.h
/// @brief The versions of the libraries rivulet links, as their headers and runtimes report
/// them, for `rivulet --version` and output metadata.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace rivulet::cli {

/// (name, version) for OpenVDB, OpenEXR, OpenColorIO, OpenImageIO, Embree, TBB.
std::vector<std::pair<std::string, std::string>> library_versions();

}  // namespace rivulet::cli
