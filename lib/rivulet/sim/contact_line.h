/// @file contact_line.h
/// @brief The shape of a drop's contact line (its footprint on the glass), carried as state.
///
/// The footprint is a front half-ellipse of semi-axes (front, half_width) ahead of the centre
/// along `axis`, a rear half-ellipse (rear, half_width) behind it, and, when the rear has a
/// corner, the wedge of the two lines from a tip on the axis tangent to the rear ellipse at
/// half-angle phi (cot phi = corner_cot): the rounded rear of Podgorski, Flesselles & Limat 2001
/// (PRL 87:036102) that grows a corner "evolving from flat to 60 degrees" as the drop speeds up.
/// Resting drops add a pinned, irregular outline: Fourier modes 2-5 of the contact radius, their
/// phases and relative sizes from the drop's id, scaled by `noise` (contact-line pinning on the
/// glass's defects). Lengths are relative; the footprint is scaled to the area pi a^2 of the drop's
/// round cap and keeps the cap's height, as Le Grand, Daerr & Limat 2005 (JFM 541:293) see running
/// drops "become longer and thinner but maintain a constant height", so volume is conserved
/// exactly by any shape.
///
/// The law (contact_line.cpp): a running drop's front and rear contact angles follow Cox-Voinov,
/// theta_f^3 = theta_a^3 + 90 Ca and theta_b^3 = theta_r^3 - 90 Ca (the ln factor of pearling.h),
/// the sides keep the mean angle, and at the cap's height each semi-axis goes as
/// sqrt(tan(theta_mean / 2) / tan(its angle / 2)) (contact_line.cpp says why the root). The rear
/// angle is held at theta_r / 2 or more; past Ca_c = theta_r^3 / 90 the rear keeps its rounded
/// shape and the corner takes over, Ca sin(phi) = Ca_c. A resting drop relaxes toward round but
/// stays pinned within `pinning` of the hysteresis band (an end whose angle lies within [theta_r,
/// theta_a] need not move). Shapes relax at the contact line's own rate (friction.h): tau = beta
/// eta a / (gamma theta^2).
#pragma once

#include <cstdint>

namespace rivulet::sim {

/// The contact line's shape, in units of the round cap's base radius (before scaling to area).
struct ContactLine {
  double axis_x = 0, axis_y = -1;  ///< unit vector from the centre to the front
  double front = 1, rear = 1;      ///< semi-axes along the axis, ahead and behind
  double half_width = 1;           ///< semi-axis across
  double corner_cot = 0;           ///< cot of the rear corner's half-angle phi; 0: rounded rear
  double noise = 0;                ///< amplitude of the pinned outline's modes

  bool round() const {
    return front == 1 && rear == 1 && half_width == 1 && corner_cot == 0 && noise == 0;
  }
};

/// What the shape law needs of the glass under the drop (shape_angles() fills the rest).
struct ShapeAngles {
  double advancing_rad = 0, receding_rad = 0, mean_rad = 0;
  double tan_half_mean = 0;              ///< tan(theta_mean / 2)
  double advancing3 = 0, receding3 = 0;  ///< theta_a^3, theta_r^3
  double corner_ca = 0;                  ///< Ca_c
  double band_lo = 1, band_hi = 1;       ///< semi-axes at the advancing and receding angles
};
/// The angles of a glass, with what follows from them computed once.
ShapeAngles shape_angles(double advancing_rad, double receding_rad, double mean_rad);

/// The shape a drop running at capillary number Ca tends to (along its motion, unit ux, uy).
ContactLine running_shape(double capillary_number, double ux, double uy, const ShapeAngles& a);
/// The shape a resting drop of shape `now` tends to: toward round, but pinned within `pinning`
/// (0..1) of the hysteresis band, and with the pinned outline of amplitude `noise`.
ContactLine resting_shape(const ContactLine& now, const ShapeAngles& a, double pinning,
                          double noise);
/// Moves `shape` toward `target` by the fraction `rate` (0..1) of the way.
void relax_toward(ContactLine& shape, const ContactLine& target, double rate);
/// Relaxation time (s) of the contact line of a drop of base radius a: beta eta a/(gamma theta^2).
double shape_relax_time_s(double base_radius_m, double mean_angle_rad, double friction_beta);
/// The footprint of two merged drops (centres dx, dy apart, base radii a1, a2, merged radius a):
/// stretched along the line between them, before it relaxes.
ContactLine merged_shape(double dx, double dy, double a1, double a2, double a);

/// Half the footprint's width across its axis over the round base radius (the trail's width), at
/// the area of the round cap (the pinned outline's modes left out).
double footprint_half_width(const ContactLine& shape);

/// A contact line prepared for evaluation: radius(c, s) is the contact radius, in units of the
/// round base radius, in the direction (c, s) (a unit vector in pane coordinates).
class Footprint {
 public:
  Footprint() = default;
  Footprint(const ContactLine& shape, std::uint64_t drop_id);

  bool round() const { return round_; }
  /// Contact radius over the round base radius in direction (c, s).
  double radius(double c, double s) const;
  /// The largest radius in any direction (bounds the footprint).
  double max_radius() const { return max_radius_; }
  /// Footprint length along the axis and width across it, over the round base radius.
  double length() const { return scale_ * (front_ + tip_); }
  double width() const { return 2 * scale_ * half_width_; }

 private:
  double unscaled(double c, double s) const;

  bool round_ = true;
  double ax_ = 0, ay_ = -1;
  double front_ = 1, rear_ = 1, half_width_ = 1;
  double tip_ = 1;                    ///< distance of the rear tip (the corner's, or rear)
  double corner_cot_ = 0, span_ = 0;  ///< cot phi; |s|/(-c) below which the wedge holds
  double noise_re_[4] = {}, noise_im_[4] = {};  ///< modes 2-5: amplitude times e^(i phase)
  double scale_ = 1, max_radius_ = 1;
};

}  // namespace rivulet::sim
