/// @file plate_sequence.h
/// @brief A plate as a frame sequence (`beach.####.exr`, `beach.%04d.dpx`, or one file), in the
/// core frame grammar (lib/rivulet/core/frames.h), read frame by frame in any order. A missing
/// frame is an error naming it, unless `--missing-frames black|hold` says to put black or the
/// nearest earlier frame in its place (DESIGN.md "Compositing" step 1).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rivulet/core/frames.h"
#include "rivulet/io/plate.h"
#include "rivulet/io/plate_reader.h"

namespace rivulet::io {

/// What to do about a frame whose file does not exist.
enum class MissingFrames { Error, Black, Hold };

/// "error", "black" or "hold"; throws UsageError listing them otherwise.
MissingFrames parse_missing_frames(const std::string& text);
std::string to_string(MissingFrames policy);

struct PlateSequenceOptions {
  PlateReadOptions read;
  MissingFrames missing = MissingFrames::Error;
};

/// How a frame was filled.
enum class PlateSource { File, Held, Black };

class PlateSequence {
 public:
  /// `pattern`: a frame pattern or one file name (a name of an existing file is taken as that
  /// file, even when it holds `#`, `@` or `%`). `frames`: the frames to read, in order (as
  /// core::parse_frame_list gives them); empty means every frame on disk (or the one file).
  /// Throws FrameError when no frame is given and none is found, naming the pattern.
  PlateSequence(const std::string& pattern, const std::vector<int>& frames,
                PlateSequenceOptions options = {});

  const std::vector<int>& frames() const { return frames_; }
  bool single_file() const { return literal_ || !pattern_.has_token(); }
  const core::FramePattern& pattern() const { return pattern_; }
  /// The file of `frame` (the one file for a single-file plate).
  std::string path_of(int frame) const;

  /// Reads `frame` (thread-safe; any order). plate.frame is `frame`; source() says how it was
  /// filled. A missing file is a FrameError naming the frame and the file (policy `error`), a
  /// black plate with the windows and metadata of the nearest existing frame (`black`), or that
  /// nearest earlier (else later) frame's pixels (`hold`). Damaged files are errors whatever
  /// the policy.
  Plate read(int frame, PlateSource* source = nullptr) const;

 private:
  std::optional<int> nearest_existing(int frame, bool earlier_first) const;

  std::string text_;
  bool literal_ = false;
  core::FramePattern pattern_;
  std::vector<int> frames_;
  std::vector<int> on_disk_;
  PlateSequenceOptions options_;
};

}  // namespace rivulet::io
