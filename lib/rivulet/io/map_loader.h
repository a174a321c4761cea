/// @file map_loader.h
/// @brief Loads a texture map (affinity map of thesis 10.1/16.3.1, emit mask, flow map) from any
/// image format OpenImageIO reads into a sim::Map2D, without colour conversion: integer images
/// give their code values normalised to 0-1 (8-bit v/255, 16-bit v/65535), float images their
/// values as stored. Row 0 of the map is the image's top row.
#pragma once

#include <string>

#include "rivulet/sim/map2d.h"

namespace rivulet::io {

/// Reads the first subimage of `path`, all its channels. Throws IoError naming the file when it
/// is missing, not an image OIIO reads, damaged, deep, empty or has no channels.
sim::Map2D load_map(const std::string& path);

}  // namespace rivulet::io
