/// @file output_check.h
/// @brief The one check every command makes of its outputs before any work (DESIGN.md "Errors
/// and bad input" and "CLI": inputs are never overwritten, `--no-clobber` refuses existing
/// outputs, outputs go to writable folders). A command lists the files it reads and writes, each
/// under the option or config key that named it, as one file or a frame pattern over frames:
///
///   core::RunFiles files;
///   files.input("--config", config_path);
///   files.input("--plate", plate_pattern, frames);
///   files.output("--out", out_pattern, frames);
///   files.output("--json", json_path);
///   files.check({no_clobber});  // throws OutputError naming the option and the path
///
/// Every failure is one OutputError whose message starts with the option and the path at fault.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"

namespace rivulet::core {

/// An output that cannot be written safely: it names an input or another output of the same run,
/// exists under --no-clobber, is not a regular file, or its folder cannot be written.
class OutputError : public Error {
  using Error::Error;
};

/// Files named by one option: one file, or a frame pattern expanded for some frames.
struct FileSet {
  std::string option;                   ///< "--out", "--config", "surface.affinity_map"
  std::string text;                     ///< the file or the pattern as given
  std::optional<FramePattern> pattern;  ///< set for a pattern (then `frames` are expanded)
  std::vector<int> frames;              ///< the frames of a pattern
  /// The files, each once, in frame order.
  std::vector<std::string> paths() const;
};

/// An output pattern of `option`. Throws OutputError when it has no frame token but
/// `frame_count` > 1 frames would be written into the one file:
///   "--out 'a.exr' has no frame token (####, %04d or @) but 3 frames are written"
FramePattern output_pattern(const std::string& option, const std::string& text,
                            std::size_t frame_count);

/// What the check allows.
struct OutputPolicy {
  /// --no-clobber: an output that exists is an error, and each output (file or sequence) is
  /// claimed for this process first, so that two runs started at once cannot both write it.
  bool no_clobber = false;
};

/// The lock file that claims the output `text` (a file or a pattern) under --no-clobber: a hidden
/// `.NAME.rivulet-lock` beside it, locked with flock() for the life of the process (the kernel
/// lets go when the process ends however it ends) and removed at exit.
std::string no_clobber_lock_path(const std::string& text);

/// The inputs and outputs of one run of a command.
class RunFiles {
 public:
  /// One file read. An empty path is ignored (an option not given).
  RunFiles& input(const std::string& option, const std::string& path);
  /// The files of `pattern` for `frames` (the one file when it has no frame token).
  RunFiles& input(const std::string& option, const FramePattern& pattern,
                  const std::vector<int>& frames);
  /// One file written. An empty path is ignored.
  RunFiles& output(const std::string& option, const std::string& path);
  RunFiles& output(const std::string& option, const FramePattern& pattern,
                   const std::vector<int>& frames);

  const std::vector<FileSet>& inputs() const { return inputs_; }
  const std::vector<FileSet>& outputs() const { return outputs_; }

  /// Checks every output file against the inputs (the same file by path, link or hard link),
  /// against the other outputs, against `policy`, and that it is not an existing folder, FIFO or
  /// device; then makes the output folders and checks each can be written (core/atomic_file.h
  /// check_writable). Throws OutputError with one of:
  ///   "--out 'a.exr' would overwrite the input 'a.exr' (--plate)"
  ///   "--vdb 'x.0001.vdb' is also written by --aov (each output needs its own file)"
  ///   "--out 'a.exr' exists and --no-clobber is given"
  ///   "--out 'a.####.exr' is being written by another run (--no-clobber)"
  ///   "--json 'out' exists and is not a regular file"
  ///   "--out: cannot write 'a.exr': folder 'x' is not writable (Permission denied)"
  void check(const OutputPolicy& policy = {}) const;

 private:
  RunFiles& add(std::vector<FileSet>& sets, const std::string& option, const std::string& path);
  RunFiles& add(std::vector<FileSet>& sets, const std::string& option, const FramePattern& pattern,
                const std::vector<int>& frames);

  std::vector<FileSet> inputs_, outputs_;
};

}  // namespace rivulet::core
