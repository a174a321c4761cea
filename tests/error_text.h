/// @file error_text.h
/// @brief The one test helper for asserting the exact text of an error a user sees (as OCIO's
/// OCIO_CHECK_THROW_WHAT does): the message of the exception of the expected type, so that a
/// test compares it whole.
///
///   EXPECT_EQ(error_text<FrameError>([] { parse_frame_list("1-"); }), "bad frame list ...");
#pragma once

#include <string>
#include <utility>

namespace rivulet::test {

/// The what() of the `E` that `f()` throws, or "no error" when it returns. An exception of
/// another type is not caught, so it fails the test that called this.
template <class E, class F>
std::string error_text(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const E& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace rivulet::test
