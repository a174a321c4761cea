// Tests of the error family: context is prepended layer by layer, and with_context rethrows the
// same type so callers can still catch the specific error.
#include "rivulet/core/error.h"

#include <gtest/gtest.h>

namespace rivulet {
namespace {

TEST(Error, ContextIsPrependedAtEachLayer) {
  IoError e("File does not exist: \"beach.0001.exr\"");
  e.add_context("reading plate");
  e.add_context("frame 1001");
  EXPECT_STREQ(e.what(), "frame 1001: reading plate: File does not exist: \"beach.0001.exr\"");
  EXPECT_EQ(e.message(), e.what());
}

TEST(Error, WithContextKeepsTheTypeAndReturnsTheValue) {
  try {
    with_context("frame 12", []() -> int { throw FrameError("no AOV file"); });
    FAIL() << "no error";
  } catch (const FrameError& e) {
    EXPECT_STREQ(e.what(), "frame 12: no AOV file");
  }
  EXPECT_EQ(with_context("unused", [] { return 7; }), 7);
}

TEST(Error, EveryKindIsAnError) {
  const auto message_of = [](auto error) {
    try {
      throw error;
    } catch (const Error& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(message_of(ConfigError("c")), "c");
  EXPECT_EQ(message_of(ValueError("v")), "v");
  EXPECT_EQ(message_of(ColorError("o")), "o");
  EXPECT_EQ(message_of(UsageError("u")), "u");
}

}  // namespace
}  // namespace rivulet
