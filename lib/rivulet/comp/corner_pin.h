/// @file corner_pin.h
/// @brief `--corner-pin FILE`: the pane placed on a tracked window, four corners per frame
/// (DESIGN.md "Compositing" step 2; format in docs/comp.md). Each line of the file is
/// `frame blx bly brx bry trx try tlx tly` — the plate pixel positions of the pane's
/// bottom-left, bottom-right, top-right and top-left corners in Nuke's CornerPin2D convention
/// (x right from the display window's left edge, y up from its bottom edge, pixel edges: the
/// full frame is 0 0 W 0 W H 0 H). Separators are spaces, tabs or commas; `#` starts a comment;
/// a first line that does not start with a number is a header (`frame,blx,...`).
#pragma once

#include <array>
#include <map>
#include <string>

#include "rivulet/comp/image/homography.h"

namespace rivulet::comp {

class CornerPinTrack {
 public:
  /// Reads the file. Throws IoError when it cannot be read, ValueError naming the file, line
  /// and value when a line is not a frame number and eight finite numbers, or repeats a frame.
  static CornerPinTrack read(const std::string& path);

  const std::string& path() const { return path_; }
  bool has(int frame) const { return corners_.count(frame) != 0; }
  /// The four corners of `frame` in Nuke's convention (bottom-left first). FrameError naming the
  /// file and the frames it has when the frame is missing.
  const std::array<Vec2, 4>& corners(int frame) const;
  /// The map from a pane-filling virtual frame of `virtual_w` x `virtual_h` pixels (y down) to
  /// plate pixel coordinates (y down, relative to a display window `display_h` pixels high).
  /// ValueError naming the file, line and frame for a degenerate or non-convex pin.
  Homography homography(int frame, double virtual_w, double virtual_h, double display_h) const;

 private:
  std::string path_;
  std::map<int, std::array<Vec2, 4>> corners_;
  std::map<int, int> lines_;  ///< frame -> line number, for messages
};

}  // namespace rivulet::comp
