/// @file error.h
/// @brief rivulet's exception family. Each layer that catches an Error may add context in front
/// of the message (OCIO style: "reading plate beach.0001.exr: data window ... "), then rethrow.
#pragma once

#include <stdexcept>
#include <string>

namespace rivulet {

/// Base of every error a user can cause. The message names the thing at fault.
class Error : public std::exception {
 public:
  explicit Error(std::string message) : message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }
  const std::string& message() const noexcept { return message_; }
  /// Prepend "context: " to the message (used while unwinding through layers).
  void add_context(const std::string& context) { message_ = context + ": " + message_; }

 private:
  std::string message_;
};

/// A config file or --set override is wrong (message carries file:line:column and the key).
class ConfigError : public Error {
  using Error::Error;
};
/// A value is outside what is allowed (message names the value and the range).
class ValueError : public Error {
  using Error::Error;
};
/// A frame pattern or frame list is malformed, or a frame is missing.
class FrameError : public Error {
  using Error::Error;
};
/// A file cannot be read or written, or is damaged.
class IoError : public Error {
  using Error::Error;
};
/// Colour management: unknown colour space, display or view, or a bad OCIO config.
class ColorError : public Error {
  using Error::Error;
};
/// The command line is wrong.
class UsageError : public Error {
  using Error::Error;
};

/// Calls f(); if it throws an Error, adds `context` to it and rethrows the same type.
template <class F>
decltype(auto) with_context(const std::string& context, F&& f) {
  try {
    return f();
  } catch (Error& e) {
    e.add_context(context);
    throw;
  }
}

}  // namespace rivulet
