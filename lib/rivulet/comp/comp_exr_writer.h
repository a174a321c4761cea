/// @file comp_exr_writer.h
/// @brief Writes one comp frame as an OpenEXR file with OpenEXR directly (DESIGN.md
/// "Compositing" step 8): R, G, B (and A) plus the requested layers, Nuke's channel names
/// (`drops.R` ... `drops.A`, `trails.*`, `stmap.R`, `stmap.G`), the plate's display window and a
/// data window holding the plate's and every pixel the drops touch; written atomically.
#pragma once

#include <string>

#include <OpenEXR/ImfCompression.h>
#include <OpenEXR/ImfHeader.h>

#include "rivulet/comp/compositor.h"

namespace rivulet::comp {

struct CompExrOptions {
  bool alpha = true;  ///< write A
  bool half = true;   ///< colour channels as half (stmap is always float)
  Imf::Compression compression = Imf::ZIP_COMPRESSION;
};

/// Writes `result` to `path`. `header` carries the metadata to keep (the plate's, the output
/// colour space, the command line); its windows, channels and compression are set here.
/// Throws IoError naming the path.
void write_comp_exr(const std::string& path, const CompResult& result, const LayerSet& layers,
                    Imf::Header header, const CompExrOptions& options);

}  // namespace rivulet::comp
