/// @file optics.h
/// @brief Geometric optics at a smooth interface: Snell's law in vector form and the unpolarised
/// Fresnel reflectance of a dielectric (thesis 2.11 and 17.6, which used RenderMan's refract()).
/// Refractive indices of the media rivulet composites through.
#pragma once

#include <optional>

#include <Imath/ImathVec.h>

namespace rivulet::comp {

inline constexpr double kIorAir = 1.0;
inline constexpr double kIorWater = 1.333;
inline constexpr double kIorGlass = 1.52;

using Vec3 = Imath::V3d;

/// The direction a unit ray `d` takes through an interface with unit normal `n` (either side; it
/// is flipped to face the incoming ray) going from index n1 to n2. Empty on total internal
/// reflection.
std::optional<Vec3> refract(const Vec3& d, const Vec3& n, double n1, double n2);

/// Mirror reflection of `d` about the plane with normal `n`.
Vec3 reflect(const Vec3& d, const Vec3& n);

/// Unpolarised Fresnel reflectance (mean of s and p) for a ray `d` meeting normal `n` going from
/// n1 to n2; 1 on total internal reflection.
double fresnel_reflectance(const Vec3& d, const Vec3& n, double n1, double n2);

}  // namespace rivulet::comp
