/// @file exr_core.h
/// @brief rivulet's one wrapper of OpenEXR's Core C API (openexr.h), which parses headers without
/// allocating pixel buffers and checks every attribute size against the file (DESIGN.md "Errors
/// and bad input": damaged files are refused with a message, never a crash): the magic-number
/// test, a read context closed on every path, one error handler that keeps the Core's message for
/// the thread, and `printable` for header text in messages and JSON. Used by the plate header
/// checks (plate_header.h) and `rivulet info`'s report (exr_info.h).
#pragma once

#include <cstddef>
#include <string>

#include <OpenEXR/openexr.h>

namespace rivulet::io {

/// True when `bytes` (of `size`) start with OpenEXR's magic number 76 2f 31 01.
bool is_exr_magic(const unsigned char* bytes, std::size_t size);
/// True when the file at `path` starts with OpenEXR's magic number (false when unreadable).
bool is_exr_file(const std::string& path);

/// `text` as printable UTF-8: control bytes, DEL and invalid UTF-8 shown as \xNN (damaged files
/// hold anything; messages stay one line and JSON stays valid).
std::string printable(const std::string& text);

/// A Core read context on one file, closed by the destructor.
class ExrCoreFile {
 public:
  /// Starts reading the header of `path` with `init`, whose error handler is replaced by the one
  /// that records the Core's message. Check ok() before using get().
  explicit ExrCoreFile(const std::string& path,
                       exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER);
  ~ExrCoreFile();
  ExrCoreFile(const ExrCoreFile&) = delete;
  ExrCoreFile& operator=(const ExrCoreFile&) = delete;

  bool ok() const { return result_ == EXR_ERR_SUCCESS; }
  /// What exr_start_read returned.
  exr_result_t result() const { return result_; }
  exr_const_context_t get() const { return context_; }

  /// The Core's last message on this thread for `result`, "message (EXR_ERR_NAME)", printable.
  static std::string error(exr_result_t result);

 private:
  exr_context_t context_ = nullptr;
  exr_result_t result_ = EXR_ERR_SUCCESS;
};

}  // namespace rivulet::io
