// Tests of the OpenEXR Core wrapper: the magic number, printable header text (control bytes and
// invalid UTF-8 escaped, valid UTF-8 kept), and the Core's own message kept for a failed open.
#include "rivulet/io/exr_core.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plate_test_support.h"

namespace rivulet::io {
namespace {

TEST(ExrCore, MagicNumberDecidesWhatIsExr) {
  const unsigned char exr[] = {0x76, 0x2f, 0x31, 0x01, 0x02};
  const unsigned char vdb[] = {0x20, 0x42, 0x44, 0x56};
  EXPECT_TRUE(is_exr_magic(exr, 5));
  EXPECT_FALSE(is_exr_magic(exr, 3));  // too short to tell
  EXPECT_FALSE(is_exr_magic(vdb, 4));
  const auto dir = testing::temp_folder("exr-core-magic");
  testing::write_test_exr(dir + "/a.exr", Imf::Header(4, 3), {"R", "G", "B"});
  std::ofstream(dir + "/b.exr") << "not an exr";
  EXPECT_TRUE(is_exr_file(dir + "/a.exr"));
  EXPECT_FALSE(is_exr_file(dir + "/b.exr"));
  EXPECT_FALSE(is_exr_file(dir + "/missing.exr"));
}

TEST(ExrCore, PrintableEscapesControlBytesAndBrokenUtf8) {
  EXPECT_EQ(printable("R"), "R");
  EXPECT_EQ(printable(std::string("a\x01\xff", 3)), "a\\x01\\xff");
  EXPECT_EQ(printable("tab\there\x7f"), "tab\\x09here\\x7f");
  EXPECT_EQ(printable("caf\xc3\xa9"), "caf\xc3\xa9");        // é, valid UTF-8, kept
  EXPECT_EQ(printable("caf\xc3"), "caf\\xc3");               // cut in the middle of a sequence
  EXPECT_EQ(printable("\xe2\x82\xac 5"), "\xe2\x82\xac 5");  // €
}

TEST(ExrCore, AFailedOpenKeepsTheCoresMessage) {
  const auto dir = testing::temp_folder("exr-core-open");
  std::ofstream(dir + "/b.exr") << "not an exr at all, but long enough to be read";
  const ExrCoreFile bad(dir + "/b.exr");
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.get(), nullptr);
  EXPECT_THAT(ExrCoreFile::error(bad.result()), ::testing::EndsWith("(EXR_ERR_FILE_BAD_HEADER)"));
  testing::write_test_exr(dir + "/a.exr", Imf::Header(4, 3), {"R", "G", "B"});
  const ExrCoreFile good(dir + "/a.exr");
  ASSERT_TRUE(good.ok());
  int parts = 0;
  EXPECT_EQ(exr_get_count(good.get(), &parts), EXR_ERR_SUCCESS);
  EXPECT_EQ(parts, 1);
}

}  // namespace
}  // namespace rivulet::io
