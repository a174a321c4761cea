/// @file cryptomatte.h
/// @brief Per-drop IDs as a Cryptomatte layer (Psyop's Cryptomatte specification 1.2; DESIGN.md
/// "Compositing"): each drop is named `drop <id>` after its stable sim id, hashed with
/// MurmurHash3_x86_32 (seed 0) and stored as the float32 with that bit pattern (the exponent
/// moved off 0 and 255, as the specification asks, so no id reads as a denormal, Inf or NaN).
/// Each plate pixel holds (id, coverage) pairs ranked by coverage, from the AOVs' `id.Y` and
/// `mask.Y` sampled through the pane's placement (and the corner pin) like the motion layers.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "rivulet/comp/holdout.h"
#include "rivulet/comp/image/homography.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

/// MurmurHash3_x86_32 of `data` (Austin Appleby's reference algorithm).
std::uint32_t murmur3_x86_32(const std::string& data, std::uint32_t seed = 0);

/// The specification's float id of `name`: MurmurHash3 with exponent 0 or 255 changed (bit 23
/// flipped), reinterpreted as float32.
float cryptomatte_id(const std::string& name);
/// The bit pattern of cryptomatte_id(name), as the manifest writes it in 8 hex digits.
std::uint32_t cryptomatte_id_bits(const std::string& name);
/// `drop <id>`: the name a drop has in the layer and its manifest.
std::string drop_name(std::uint64_t drop_id);

/// The layer's name, and the metadata key: the first 7 hex digits of its MurmurHash3.
inline constexpr const char* kCryptoLayer = "CryptoDrops";
std::string cryptomatte_key(const std::string& layer);

/// The AOVs' drop ids and coverage over their raster (row 0 at the top).
struct PaneIds {
  int width = 0, height = 0;
  double pane_width_m = 0, pane_height_m = 0;
  std::vector<float> ids;       ///< `id.Y`: the sim's drop id, 0 where there is none
  std::vector<float> coverage;  ///< `mask.Y`
};

/// The Cryptomatte layer over `window`: kRanks (id, coverage) pairs a pixel, ranked by coverage,
/// the first pair in CryptoDrops00.R/G, the second in .B/.A, the third in CryptoDrops01.R/G and
/// so on; unused ranks are (0, 0). The coverages of a pixel sum to at most 1. `drop_ids` lists
/// every drop id present, ascending (for the manifest).
struct PlateCryptomatte {
  static constexpr int kRanks = 4;
  static constexpr int kFloats = kRanks * 2;
  io::PixelBox window;
  std::vector<float> pairs;
  std::vector<std::uint64_t> drop_ids;
};

/// Samples `ids` at kSamples x kSamples points of every pixel of `window` (absolute pixels of a
/// plate whose display window is `display`), mapped into the pane by `geometry` and, with a
/// corner pin, `pin` (geometry's pixels to the plate's); a sample gives its drop the AOV
/// coverage there over the number of samples.
PlateCryptomatte plate_cryptomatte(const PaneIds& ids, const PaneGeometry& geometry,
                                   const io::PixelBox& display, const io::PixelBox& window,
                                   const Homography* pin = nullptr);

/// Scales every coverage by 1 - matte (the holdout); ids stay as they are.
void hold_out_cryptomatte(PlateCryptomatte& layer, const HoldoutMatte& matte);

/// The specification's metadata of the layer: cryptomatte/<key>/name, hash, conversion and
/// manifest (JSON, `{"drop 12": "<8 hex digits>", ...}`).
std::vector<std::pair<std::string, std::string>> cryptomatte_metadata(
    const std::vector<std::uint64_t>& drop_ids);

}  // namespace rivulet::comp
