/// @file comp_exr_writer.h
/// @brief The channels of one comp frame (DESIGN.md "Compositing" step 8) as an OpenEXR file,
/// through exr_image_writer.h: R, G, B (and A) plus the requested layers with Nuke's channel
/// names (`drops.R` ... `drops.A`, `trails.*`, `stmap.R`, `stmap.G`, `forward.u`, `forward.v`,
/// `backward.u`, `backward.v`), over the beauty's display and data windows. Each two-channel
/// layer has a third channel, which Blender's compositor needs to read it (it shows a two-channel
/// pass as missing): `stmap.B` (0) and `forward.A`, `backward.A` (the drops' coverage), in the
/// orders Blender maps (R G B; u v A). A Cryptomatte layer follows its specification's names.
#pragma once

#include <string>
#include <vector>

#include "rivulet/io/exr_image_writer.h"
#include "rivulet/io/plate.h"

namespace rivulet::io {

/// The images of a comp frame. Every image covers the beauty's data window.
struct CompImages {
  const Plate* beauty = nullptr;              ///< premultiplied RGBA; required
  const Plate* drops = nullptr;               ///< the drops-only layer, when wanted
  const Plate* trails = nullptr;              ///< the trails-only layer, when wanted
  const std::vector<float>* stmap = nullptr;  ///< s, t per pixel, when wanted (always float)
  /// Forward u, v, A and backward u, v, A per pixel, when wanted (always float).
  const std::vector<float>* motion = nullptr;
  /// Cryptomatte (id, coverage) pairs, `cryptomatte_floats` a pixel (a multiple of 4), when
  /// wanted: written as `<cryptomatte_layer>00.R/G/B/A`, `...01.R/G/B/A`, ... (always float).
  const std::vector<float>* cryptomatte = nullptr;
  int cryptomatte_floats = 0;
  std::string cryptomatte_layer = {};  ///< the layer name, e.g. CryptoDrops
};

struct CompExrOptions {
  bool alpha = true;     ///< write the beauty's A (the layers always have theirs)
  bool half = true;      ///< colour channels as half (stmap is always float)
  int compression = -1;  ///< Imf::Compression; -1: ZIP
};

/// Writes `images` to `path` with `metadata` (the plate's, the output colour space, the command
/// line). Throws IoError naming the path.
void write_comp_exr(const std::string& path, const CompImages& images, const ExrMetadata& metadata,
                    const CompExrOptions& options);

}  // namespace rivulet::io
