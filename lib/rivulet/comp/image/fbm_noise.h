/// @file fbm_noise.h
/// @brief Fractional Brownian motion of 2-D gradient noise, for the thesis's distortion shader
/// (17.3-17.4: fBm(p, 0.1, 0.2, 0.1) offsets of the texture lookup) and the wet film's ripples.
/// Lattice gradients come from the counter-based RNG, so the noise is fixed to the glass and the
/// same on every run and thread.
#pragma once

#include <cstdint>

#include <Imath/ImathVec.h>

namespace rivulet::comp {

/// Two independent fBm channels at point (x, y) (in noise cells), each in about [-1, 1].
Imath::V2f fbm2(double x, double y, std::uint64_t seed, int octaves = 3, double gain = 0.5);

}  // namespace rivulet::comp
