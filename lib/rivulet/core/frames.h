/// @file frames.h
/// @brief Frame lists in oiiotool's grammar and frame-sequence file patterns.
///
/// Frame lists (as `oiiotool --frames`): comma-separated items, each `N`, `A-B` (inclusive;
/// `10-1` counts down), `A-BxS` (every S-th frame from A), `A-ByS` (the frames of A-B that
/// A-BxS leaves out), with negative frames written as `-5--2`:
///
///   parse_frame_list("1,5,10-20x5") == {1, 5, 10, 15, 20}
///   parse_frame_list("1-10y3")      == {2, 3, 5, 6, 8, 9}
///
/// Patterns: `name.####.exr` (one digit per `#`, as in Nuke and Houdini; oiiotool reads each
/// `#` as four digits), `name.%04d.exr` (printf), `name.@@@.exr` (one digit per `@`). Frames
/// are written as printf's `%0Nd` does, in Nuke and oiiotool alike: the width counts the sign
/// (-5 in `####` is `-005`), and wider numbers are not cut (12345 in `####` is `12345`).
#pragma once

#include <string>
#include <vector>

namespace rivulet::core {

/// The frames of an oiiotool frame list, in order (duplicates kept). Throws FrameError naming
/// the text and the item at fault.
std::vector<int> parse_frame_list(const std::string& text);

/// A sorted frame list compressed for messages: {1,2,3,4,6,7,8} -> "1-4,6-8"; {} -> "none".
std::string describe_frames(const std::vector<int>& frames);

/// A file name with at most one frame token; a name without one stands for a single file.
class FramePattern {
 public:
  /// Throws FrameError for a pattern with more than one frame token.
  static FramePattern parse(const std::string& text);

  bool has_token() const { return token_size_ > 0; }
  /// Digits of zero padding (0 for `%d`); 0 without a token.
  int padding() const { return padding_; }
  /// The file name of `frame` (the text unchanged when there is no token).
  std::string expand(int frame) const;
  /// The frames whose files exist, sorted. The token must be in the file name, not in a folder
  /// (FrameError otherwise); a missing folder or a pattern without a token gives no frames.
  std::vector<int> frames_on_disk() const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::size_t token_pos_ = 0;
  std::size_t token_size_ = 0;
  int padding_ = 0;
};

}  // namespace rivulet::core
