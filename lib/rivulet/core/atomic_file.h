/// @file atomic_file.h
/// @brief Outputs written atomically: to a temporary name in the same folder, fsync'd, then
/// renamed over the final name. A killed process leaves at most a hidden temporary file, never a
/// half-written file under the final name.
#pragma once

#include <string>
#include <string_view>

namespace rivulet::core {

/// A file being written. Write to temp_path() (with any library), then commit(). If commit() is
/// never reached the temporary is removed by the destructor.
class AtomicFile {
 public:
  /// Throws IoError when the folder of `final_path` does not exist or is not writable.
  explicit AtomicFile(std::string final_path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// ".name.rivulet-tmp-PID-N.ext" beside the final file (the extension kept, so libraries that
  /// pick a format from it still do).
  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }
  /// fsyncs the temporary and renames it to the final path. Throws IoError on failure.
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

/// Writes `contents` to `path` atomically.
void write_file_atomically(const std::string& path, std::string_view contents);

/// Makes the folders of an output path that do not exist yet (as a renderer does for its output
/// folders), then throws IoError naming `path` if a file could not be created there (a folder that
/// cannot be made, no permission), leaving no file behind. Used to check outputs before long work.
void check_writable(const std::string& path);

}  // namespace rivulet::core
