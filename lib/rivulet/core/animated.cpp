// Animated values: linear interpolation between [frame, value] keys, held outside them.
#include "rivulet/core/animated.h"

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::core {

Animated::Animated(std::vector<std::pair<double, double>> keys) : keys_(std::move(keys)) {
  if (keys_.empty()) throw ValueError("an animated value needs at least one [frame, value] key");
  for (std::size_t k = 1; k < keys_.size(); ++k) {
    if (!(keys_[k].first > keys_[k - 1].first)) {
      throw ValueError(
          fmt::format("animated keys must have increasing frames, but frame {} "
                      "follows frame {}",
                      keys_[k].first, keys_[k - 1].first));
    }
  }
}

double Animated::at(double frame) const {
  if (keys_.size() == 1 || frame <= keys_.front().first) return keys_.front().second;
  if (frame >= keys_.back().first) return keys_.back().second;
  std::size_t k = 1;
  while (keys_[k].first < frame) ++k;
  const auto& [f0, v0] = keys_[k - 1];
  const auto& [f1, v1] = keys_[k];
  const double t = (frame - f0) / (f1 - f0);
  return v0 + t * (v1 - v0);
}

}  // namespace rivulet::core
