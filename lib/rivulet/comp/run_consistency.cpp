// Frames of one comp run checked against each other. See run_consistency.h.
#include "rivulet/comp/run_consistency.h"

#include <cmath>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

namespace {

constexpr const char* kOneSim = "(the frames of one run come from one sim)";

bool differ(double a, double b) {
  return std::abs(a - b) > 1e-9 * std::max(1.0, std::abs(b));
}

std::string channels_text(const io::Plate& plate) {
  return plate.source_channels.empty() ? std::string("none")
                                       : fmt::format("{}", fmt::join(plate.source_channels, ","));
}

}  // namespace

void RunConsistency::check_aov(const io::AovHeader& h, const std::string& path) {
  if (!aov_) {
    aov_ = h;
    aov_path_ = path;
    return;
  }
  const io::AovHeader& r = *aov_;
  auto fail = [&](const char* attribute, const std::string& got, const std::string& expected) {
    throw ValueError(fmt::format("AOV '{}': {} {} differs from {} in '{}' {}", path, attribute, got,
                                 expected, aov_path_, kOneSim));
  };
  if (differ(h.pane_width_m, r.pane_width_m) || differ(h.pane_height_m, r.pane_height_m)) {
    fail(io::kAttrPaneSize, fmt::format("{} x {} m", h.pane_width_m, h.pane_height_m),
         fmt::format("{} x {} m", r.pane_width_m, r.pane_height_m));
  }
  if (h.drops_side != r.drops_side) {
    fail(io::kAttrDropsSide, sim::drops_side_name(h.drops_side),
         sim::drops_side_name(r.drops_side));
  }
  if (differ(h.glass_thickness_m, r.glass_thickness_m)) {
    fail(io::kAttrGlassThickness, fmt::format("{} mm", h.glass_thickness_m * 1e3),
         fmt::format("{} mm", r.glass_thickness_m * 1e3));
  }
  if (h.config_hash != r.config_hash) {
    fail(io::kAttrConfigHash, "'" + h.config_hash + "'", "'" + r.config_hash + "'");
  }
}

void RunConsistency::check_vdb(const std::string& config_hash, const std::string& path) const {
  if (!aov_ || config_hash.empty() || config_hash == aov_->config_hash) return;
  throw ValueError(fmt::format("VDB '{}': {} '{}' differs from '{}' in '{}' {}", path,
                               io::kAttrConfigHash, config_hash, aov_->config_hash, aov_path_,
                               kOneSim));
}

void RunConsistency::check_plate(const io::Plate& plate) {
  if (!plate_) {
    io::Plate reference;
    reference.path = plate.path;
    reference.frame = plate.frame;
    reference.display_window = plate.display_window;
    reference.source_channels = plate.source_channels;
    reference.has_alpha = plate.has_alpha;
    plate_ = std::move(reference);
    return;
  }
  const io::Plate& r = *plate_;
  if (plate.display_window != r.display_window) {
    throw ValueError(fmt::format(
        "plate frame {} '{}': display window {} differs from {} of frame {} '{}' (every plate "
        "frame of a run has one format)",
        plate.frame, plate.path, io::to_string(plate.display_window),
        io::to_string(r.display_window), r.frame, r.path));
  }
  if (plate.source_channels != r.source_channels || plate.has_alpha != r.has_alpha) {
    throw ValueError(fmt::format(
        "plate frame {} '{}': channels {} differ from {} of frame {} '{}' (every plate frame of "
        "a run has the same channels)",
        plate.frame, plate.path, channels_text(plate), channels_text(r), r.frame, r.path));
  }
}

}  // namespace rivulet::comp
