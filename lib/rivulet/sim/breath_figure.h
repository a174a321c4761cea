/// @file breath_figure.h
/// @brief Condensation as a breath figure (Beysens & Knobler 1986, PRL 57:1433; Beysens 1995,
/// Atmos. Res. 39:215; Family & Meakin 1988): vapour condenses at a rate q per area of glass.
/// The diffusion layer above the glass is much thicker than the drops' spacing, so the flux is
/// uniform and each drop collects the vapour of its own share of the glass, A / N: a drop alone
/// grows at constant dV/dt, R ~ t^(1/3). Drops that touch coalesce (merge.h) at the
/// volume-weighted centre, uncovering glass where new drops nucleate: the pattern becomes
/// self-similar, the water per area (~ coverage x R) grows as q t, so the mean radius grows as
/// t and the coverage saturates (about 55 % for 90 degree drops, more for flatter ones).
/// Breath figures start from micrometre drops by the million; a share of the water may stand for
/// those unresolved drops as film (the fog the compositor draws from wetness), which running
/// drops sweep up like any film.
#pragma once

#include <cstddef>

namespace rivulet::sim {

/// How a substep's condensed water is shared out.
struct CondensationSplit {
  double per_drop_m3 = 0;  ///< added to each of the drops on the glass
  double nuclei_m3 = 0;    ///< put down as new nuclei at random places
  double fog_m3 = 0;       ///< spread evenly as film: the drops too small to simulate
};

/// Splits the water condensing on `area` over dt (q in m/s) between fog (`fog` of it), new
/// nuclei (`nucleation` of it) and the growth of `n_drops` drops (the rest, in A / N shares;
/// with no drops it nucleates).
CondensationSplit condensation_split(double q_m_s, double area_m2, double dt_s, std::size_t n_drops,
                                     double nucleation, double fog = 0);

}  // namespace rivulet::sim
