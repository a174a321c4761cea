/// @file atomic_file.h
/// @brief Outputs written atomically: to a temporary name in the same folder, fsync'd, then
/// renamed over the final name. A killed process leaves at most a hidden temporary file, never a
/// half-written file under the final name. A final name that is a symlink is written through to
/// the link's target (as cp, tar and oiiotool do); one that is a FIFO, device or folder is refused.
/// The temporaries a process has open are removed when it is stopped by SIGINT or SIGTERM
/// (install_signal_cleanup), not only by the destructor.
#pragma once

#include <string>
#include <string_view>

namespace rivulet::core {

/// A file being written. Write to temp_path() (with any library), then commit(). If commit() is
/// never reached the temporary is removed by the destructor.
class AtomicFile {
 public:
  /// Throws IoError when the folder of `final_path` does not exist or is not writable, or when
  /// `final_path` exists and is not a regular file (after following symlinks).
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// ".name.rivulet-tmp-PID-N.ext" beside the final file (the extension kept, so libraries that
  /// pick a format from it still do).
  const std::string& temp_path() const { return temp_path_; }
  /// The file renamed over: the final name given, or the target of the symlink it names.
  const std::string& final_path() const { return final_path_; }
  /// fsyncs the temporary and renames it to the final path. Throws IoError on failure.
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  int temp_slot_ = -1;  ///< where the signal handler finds temp_path_
  bool committed_ = false;
};

/// Writes `contents` to `path` atomically.
void write_file_atomically(const std::string& path, std::string_view contents);

/// Makes the folders of an output path that do not exist yet (as a renderer does for its output
/// folders), then throws IoError naming `path` if a file could not be created there (a folder that
/// cannot be made, no permission), leaving no file behind. Used to check outputs before long work.
void check_writable(const std::string& path);

/// `path` itself, or for a symlink (a chain of them) the file it points to, which may not exist
/// yet; a relative link is read from the link's folder.
std::string resolve_output_path(const std::string& path);

/// Installs SIGINT and SIGTERM handlers that remove every temporary of a live AtomicFile, then
/// end the process by the same signal (so the shell still sees "terminated by SIGTERM").
void install_signal_cleanup();

}  // namespace rivulet::core
