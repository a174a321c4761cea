/// @file primaries.h
/// @brief Checks a declared set of primaries (an EXR `chromaticities` attribute) against the
/// colour space a user gave for the image, so a plate tagged AP0 but read as Rec.709 is warned
/// about (DESIGN.md "Colour"). The colour space's primaries are measured through the config itself:
/// for a transform made of a per-channel curve followed by a matrix (every camera and ACES
/// encoding), nudging one channel moves the result along that channel's primary, whatever the
/// curve.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "rivulet/color/color_system.h"

namespace rivulet::color {

/// CIE 1931 xy of the red, green and blue primaries and the white point.
struct Chromaticities {
  std::array<double, 2> red{}, green{}, blue{}, white{};
};

/// The primaries of the colour space `name` as they appear in ACES2065-1 (the
/// `aces_interchange` role), adapted to the ACES white. nullopt for data spaces, display
/// spaces and configs without the role.
std::optional<Chromaticities> measured_primaries(const ColorSystem& colors,
                                                 const std::string& name);

/// The chromaticities that an image in colour space `name` carries in an EXR `chromaticities`
/// attribute: measured_primaries() with the ACES white for the ACES spaces (AP0 and AP1
/// primaries), else adapted (Bradford) to D65, the white of the other scene-referred spaces
/// (Rec.709 and the camera gamuts). nullopt where measured_primaries() gives none.
std::optional<Chromaticities> native_chromaticities(const ColorSystem& colors,
                                                    const std::string& name);

/// `declared` adapted to the ACES white (Bradford), to compare with measured_primaries().
Chromaticities adapted_to_aces_white(const Chromaticities& declared);

/// A warning sentence when `declared` contradicts colour space `name` (a primary more than
/// `tolerance_xy` away in xy after white adaptation), else nullopt. Also nullopt when the
/// colour space's primaries cannot be measured.
std::optional<std::string> chromaticities_mismatch(const ColorSystem& colors,
                                                   const std::string& name,
                                                   const Chromaticities& declared,
                                                   double tolerance_xy = 0.01);

}  // namespace rivulet::color
