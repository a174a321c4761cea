/// @file run_consistency.h
/// @brief The frames of one comp run checked against each other (DESIGN.md "Compositing": the
/// AOV header places the pane; one run composites one sim over one plate). Every AOV read - a
/// frame's own and its trail history - must give the first one's pane size, drops side, glass
/// thickness and config hash; a raytrace VDB the AOVs' config hash; every plate frame the first
/// plate frame's display window and channels. A difference is a ValueError naming both files and
/// the attribute:
///
///   "AOV 'b.0003.exr': rivulet/paneSize 0.32 x 0.18 m differs from 0.16 x 0.09 m in 'a.0001.exr'
///    (the frames of one run come from one sim)"
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rivulet/io/aov_header.h"
#include "rivulet/io/plate.h"

namespace rivulet::comp {

class RunConsistency {
 public:
  /// The first AOV checked is the reference of the run.
  void check_aov(const io::AovHeader& header, const std::string& path);
  /// A VDB's rivulet/configHash (empty when the file has none: then nothing is checked) against
  /// the AOVs' (check_aov first).
  void check_vdb(const std::string& config_hash, const std::string& path) const;
  /// The first plate frame checked is the reference of the run.
  void check_plate(const io::Plate& plate);

 private:
  std::optional<io::AovHeader> aov_;
  std::string aov_path_;
  std::optional<io::Plate> plate_;  ///< windows, channels and path only (no pixels)
};

}  // namespace rivulet::comp
