/// @file aov_reader.h
/// @brief Reads an AOV EXR written by write_aov_exr (or any EXR with the same channels and
/// attributes) back into an AovFrame and its AovHeader, validating what it reads.
#pragma once

#include <string>
#include <vector>

#include "rivulet/field/aov_frame.h"
#include "rivulet/io/aov_header.h"

namespace rivulet::io {

struct AovImage {
  field::AovFrame frame;
  AovHeader header;
};

/// Reads the header attributes only (cheap). Throws IoError naming the file and what is missing
/// or wrong: no file, not an EXR, damaged, a missing or mistyped rivulet/paneSize,
/// rivulet/dropsSide or rivulet/glassThickness (rivulet/frame, version, configHash, commandLine
/// and framesPerSecond are optional).
AovHeader read_aov_header(const std::string& path);

/// Reads the header and the pixels of `channels` (all ten when empty); the planes of channels
/// not asked for stay empty. The frame covers the display window; pixels outside the data window
/// read as 0. Throws IoError naming the file and the channel when a channel is missing.
AovImage read_aov_exr(const std::string& path, const std::vector<field::AovChannel>& channels = {});

}  // namespace rivulet::io
