// Declared primaries (EXR `chromaticities`) against a colour space's measured primaries.
// RGB->XYZ from chromaticities and Bradford adaptation as in SMPTE RP 177 and ACES TB-2014-004.
#include "rivulet/color/primaries.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::color {

namespace {

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;  // rows

constexpr std::array<double, 2> kAcesWhite{0.32168, 0.33767};
constexpr std::array<double, 2> kD65White{0.3127, 0.3290};
// ACES AP0 and AP1 (SMPTE ST 2065-1, ACES S-2014-004).
const Chromaticities kAp0{{0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, kAcesWhite};
const Chromaticities kAp1{{0.713, 0.293}, {0.165, 0.830}, {0.128, 0.044}, kAcesWhite};
// ACES AP0 RGB to CIE XYZ (SMPTE ST 2065-1).
constexpr Mat3 kAp0ToXyz{{{0.9525523959, 0.0, 0.0000936786},
                          {0.3439664498, 0.7281660966, -0.0721325464},
                          {0.0, 0.0, 1.0088251844}}};
constexpr Mat3 kBradford{
    {{0.8951, 0.2664, -0.1614}, {-0.7502, 1.7135, 0.0367}, {0.0389, -0.0685, 1.0296}}};

Vec3 mul(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

Mat3 mul(const Mat3& a, const Mat3& b) {
  Mat3 r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}

Mat3 inverse(const Mat3& m) {
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  Mat3 r{};
  r[0][0] = (m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det;
  r[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  r[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  r[1][0] = (m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det;
  r[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  r[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  r[2][0] = (m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det;
  r[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  r[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
  return r;
}

Vec3 xyz_of(const std::array<double, 2>& xy) {
  return {xy[0] / xy[1], 1.0, (1 - xy[0] - xy[1]) / xy[1]};
}

std::array<double, 2> xy_of(const Vec3& xyz) {
  const double sum = xyz[0] + xyz[1] + xyz[2];
  return {xyz[0] / sum, xyz[1] / sum};
}

// RGB -> XYZ of a set of primaries, white mapping to Y = 1.
Mat3 rgb_to_xyz(const Chromaticities& c) {
  const Vec3 r = xyz_of(c.red), g = xyz_of(c.green), b = xyz_of(c.blue);
  const Mat3 p{{{r[0], g[0], b[0]}, {r[1], g[1], b[1]}, {r[2], g[2], b[2]}}};
  const Vec3 s = mul(inverse(p), xyz_of(c.white));
  Mat3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = p[i][j] * s[j];
  return m;
}

Mat3 bradford(const std::array<double, 2>& from_white, const std::array<double, 2>& to_white) {
  const Vec3 src = mul(kBradford, xyz_of(from_white));
  const Vec3 dst = mul(kBradford, xyz_of(to_white));
  const Mat3 scale{{{dst[0] / src[0], 0, 0}, {0, dst[1] / src[1], 0}, {0, 0, dst[2] / src[2]}}};
  return mul(inverse(kBradford), mul(scale, kBradford));
}

// `c` adapted (Bradford) to the white `white`.
Chromaticities adapted(const Chromaticities& c, const std::array<double, 2>& white) {
  const Mat3 m = mul(bradford(c.white, white), rgb_to_xyz(c));
  Chromaticities out;
  out.red = xy_of({m[0][0], m[1][0], m[2][0]});
  out.green = xy_of({m[0][1], m[1][1], m[2][1]});
  out.blue = xy_of({m[0][2], m[1][2], m[2][2]});
  out.white = white;
  return out;
}

double distance(const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

std::string describe(const Chromaticities& c) {
  return fmt::format("red {:.4f} {:.4f}, green {:.4f} {:.4f}, blue {:.4f} {:.4f}", c.red[0],
                     c.red[1], c.green[0], c.green[1], c.blue[0], c.blue[1]);
}

}  // namespace

std::optional<Chromaticities> measured_primaries(const ColorSystem& colors,
                                                 const std::string& name) {
  const auto reference = colors.role("aces_interchange");
  if (!reference || !colors.has_colorspace(name) || colors.is_data(name)) return std::nullopt;
  const auto displays = colors.display_names();
  const std::string canonical = colors.canonical_name(name);
  if (std::find(displays.begin(), displays.end(), canonical) != displays.end()) return std::nullopt;
  try {
    const auto grey = colors.convert_rgb({0.18f, 0.18f, 0.18f}, *reference, name);
    const auto base = colors.convert_rgb(grey, name, *reference);
    Chromaticities c;
    std::array<double, 2>* primaries[3] = {&c.red, &c.green, &c.blue};
    for (int channel = 0; channel < 3; ++channel) {
      auto nudged = grey;
      nudged[channel] += 0.02f;
      const auto moved = colors.convert_rgb(nudged, name, *reference);
      const Vec3 delta{double(moved[0]) - base[0], double(moved[1]) - base[1],
                       double(moved[2]) - base[2]};
      *primaries[channel] = xy_of(mul(kAp0ToXyz, delta));
    }
    c.white = kAcesWhite;
    return c;
  } catch (const Error&) {
    return std::nullopt;
  }
}

std::optional<Chromaticities> native_chromaticities(const ColorSystem& colors,
                                                    const std::string& name) {
  auto measured = measured_primaries(colors, name);
  if (!measured) return std::nullopt;
  constexpr double kSameXy = 0.005;
  for (const Chromaticities& aces : {kAp0, kAp1}) {
    if (distance(measured->red, aces.red) < kSameXy &&
        distance(measured->green, aces.green) < kSameXy &&
        distance(measured->blue, aces.blue) < kSameXy) {
      return aces;
    }
  }
  return adapted(*measured, kD65White);
}

Chromaticities adapted_to_aces_white(const Chromaticities& declared) {
  return adapted(declared, kAcesWhite);
}

std::optional<std::string> chromaticities_mismatch(const ColorSystem& colors,
                                                   const std::string& name,
                                                   const Chromaticities& declared,
                                                   double tolerance_xy) {
  const auto measured = measured_primaries(colors, name);
  if (!measured) return std::nullopt;
  const Chromaticities adapted = adapted_to_aces_white(declared);
  const double worst =
      std::max({distance(adapted.red, measured->red), distance(adapted.green, measured->green),
                distance(adapted.blue, measured->blue)});
  if (worst <= tolerance_xy) return std::nullopt;
  return fmt::format(
      "chromaticities attribute ({}, white {:.4f} {:.4f}) contradicts colour space '{}' "
      "(primaries in ACES2065-1: {}; adapted attribute: {}; off by {:.3f} in xy)",
      describe(declared), declared.white[0], declared.white[1], name, describe(*measured),
      describe(adapted), worst);
}

}  // namespace rivulet::color
