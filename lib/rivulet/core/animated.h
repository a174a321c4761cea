/// @file animated.h
/// @brief Values that may be animated: a constant, or [frame, value] keys, linear between and
/// held before the first and after the last key.
#pragma once

#include <array>
#include <utility>
#include <vector>

namespace rivulet::core {

/// A scalar curve over frames.
class Animated {
 public:
  Animated() = default;
  explicit Animated(double constant) : keys_{{0.0, constant}} {}
  /// Keys must be sorted by frame, strictly increasing (checked; ValueError otherwise).
  explicit Animated(std::vector<std::pair<double, double>> keys);
  /// Value at a (possibly fractional) frame.
  double at(double frame) const;
  bool is_constant() const { return keys_.size() <= 1; }
  const std::vector<std::pair<double, double>>& keys() const { return keys_; }

 private:
  std::vector<std::pair<double, double>> keys_{{0.0, 0.0}};
};

/// A 2-vector curve over frames (wind vectors, target points).
class AnimatedVec2 {
 public:
  AnimatedVec2() = default;
  AnimatedVec2(double x, double y) : x_(x), y_(y) {}
  AnimatedVec2(Animated x, Animated y) : x_(std::move(x)), y_(std::move(y)) {}
  std::array<double, 2> at(double frame) const { return {x_.at(frame), y_.at(frame)}; }
  const Animated& x() const { return x_; }
  const Animated& y() const { return y_; }

 private:
  Animated x_, y_;
};

}  // namespace rivulet::core
