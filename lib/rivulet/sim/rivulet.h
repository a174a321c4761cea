/// @file rivulet.h
/// @brief Rivulets: when a running drop is fed faster than a flow rate, the water it passes on
/// behind it stays joined to it as a continuous rivulet instead of a trail or a row of pearls.
///
/// The rivulet is Duffy & Moffatt's thin rivulet (1995, Chem. Eng. J. 60:141) on a plane
/// inclined at alpha: a parabolic cross-section h(s) = (theta / w)(w^2/4 - s^2) of width w and
/// edge angle theta, with the lubrication flux integrated over it,
///   Q = rho g sin(alpha) theta^3 w^4 / (420 eta),   A = theta w^2 / 6  (mean thickness theta w/6),
/// so its water moves at the mean speed u = Q / A = 3 rho g sin(alpha) theta lambda / (35 eta)
/// for a cross-section lambda = A. The edges are pinned at the receding angle (a stripe left on
/// hysteretic glass keeps any angle between theta_r and theta_a; theta_r is its widest).
///
/// Onset (derived here from that law, after the picture of Snoeijer, Le Grand-Piteira, Limat,
/// Stone & Eggers 2007, Phys. Fluids 19:042104, where above a second critical speed a rivulet
/// comes out of a running drop's cusped tail instead of pearls): a drop whose tail is a cusp
/// (past the pearling onset, pearling.h), running at U and fed lambda of water per metre of its
/// path, passes it on behind it as one rivulet with it when
///   - the stripe keeps up with the drop, its own flow at least as fast, u(lambda) >= U:
///     lambda >= 35 eta U / (3 rho g sin(alpha) theta_r); and
///   - the stripe that water makes is as wide as the drop's footprint W, so the drop has become
///     the head of a stream rather than a drop with a thread behind it: lambda >= theta_r W^2/6.
/// lambda* is the larger; the feed flow rate is Q = lambda U, so Q* = lambda* U. Below it the
/// water strands behind the drop (pearls, a trail) or the drop keeps it and grows. On a window
/// (theta_r = 15 deg, vertical) a drop at 0.1 m/s needs 45.5 uL/s by the first term, a rivulet
/// 3.2 mm wide with a 0.21 mm crest; a 5 mm wide drop needs 1.09 uL per mm by the second.
#pragma once

namespace rivulet::sim {

/// lambda* (m^2): the least water per metre of path that flows as fast as a drop at `speed_m_s`
/// on a pane inclined at `sin_tilt` with edge angle `theta_rad` (infinite on a flat pane), and
/// makes a stripe as wide as the drop's footprint `drop_width_m`.
double rivulet_onset_section_m2(double speed_m_s, double sin_tilt, double theta_rad,
                                double drop_width_m = 0);
/// Q* = lambda* U (m^3/s): the feed flow rate above which that drop leaves a rivulet.
double rivulet_onset_flow_m3_s(double speed_m_s, double sin_tilt, double theta_rad,
                               double drop_width_m = 0);
/// Width (m) of a rivulet of cross-section `section_m2` and edge angle `theta_rad`: sqrt(6 A /
/// theta).
double rivulet_width_m(double section_m2, double theta_rad);
/// Duffy & Moffatt's flux (m^3/s) of a rivulet of width `width_m`.
double rivulet_flow_m3_s(double width_m, double sin_tilt, double theta_rad);

}  // namespace rivulet::sim
