// Reading a corner-pin track: the documented format (header, comments, commas or spaces), Nuke's
// y-up corners turned into the plate's y-down pixels, and errors naming file, line and frame.
#include "rivulet/comp/corner_pin.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CornerPinTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const fs::path p =
        fs::temp_directory_path() /
        ("rivulet-pin-" +
         std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".txt");
    std::ofstream(p) << text;
    paths_.push_back(p);
    return p.string();
  }
  void TearDown() override {
    for (const auto& p : paths_) fs::remove(p);
  }
  std::vector<fs::path> paths_;
};

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST_F(CornerPinTest, ReadsHeaderCommentsAndBothSeparators) {
  const std::string p = write(
      "frame,blx,bly,brx,bry,trx,try,tlx,tly\n"
      "# tracked in Nuke\n"
      "1, 0, 0, 320, 0, 320, 160, 0, 160\n"
      "\n"
      "2 10.5 20 300 22 290 150 12 140   # second frame\n");
  const CornerPinTrack t = CornerPinTrack::read(p);
  EXPECT_TRUE(t.has(1));
  EXPECT_TRUE(t.has(2));
  EXPECT_FALSE(t.has(3));
  EXPECT_DOUBLE_EQ(t.corners(2)[0].x, 10.5);
  EXPECT_DOUBLE_EQ(t.corners(2)[0].y, 20.0);
  EXPECT_DOUBLE_EQ(t.corners(2)[3].y, 140.0);
  // Frame 1 is the full frame: the identity.
  const Homography h = t.homography(1, 320, 160, 160);
  EXPECT_NEAR(h.apply(Vec2(17.5, 40.5)).x, 17.5, 1e-9);
  EXPECT_NEAR(h.apply(Vec2(17.5, 40.5)).y, 40.5, 1e-9);
  // Frame 2's bottom-left corner (10.5, 20 up) is plate pixel (10.5, 160 - 20) y down.
  const Homography h2 = t.homography(2, 320, 160, 160);
  EXPECT_NEAR(h2.apply(Vec2(0, 160)).x, 10.5, 1e-9);
  EXPECT_NEAR(h2.apply(Vec2(0, 160)).y, 140.0, 1e-9);
}

TEST_F(CornerPinTest, MissingFrameNamesFileAndFrames) {
  const std::string p = write("1 0 0 320 0 320 160 0 160\n2 0 0 320 0 320 160 0 160\n");
  const CornerPinTrack t = CornerPinTrack::read(p);
  const std::string m = message_of([&] { t.corners(7); });
  EXPECT_THAT(m, HasSubstr(p));
  EXPECT_THAT(m, HasSubstr("frame 7"));
  EXPECT_THAT(m, HasSubstr("1-2"));
  EXPECT_THROW(t.corners(7), FrameError);
}

TEST_F(CornerPinTest, BadValuesNameLineFrameAndValue) {
  const std::string bad_value = write("1 0 0 320 0 320 160 0 160\n2 0 0 320 zero 320 160 0 160\n");
  std::string m = message_of([&] { CornerPinTrack::read(bad_value); });
  EXPECT_THAT(m, HasSubstr(bad_value + "' line 2 (frame 2): bry = 'zero'"));
  const std::string short_line = write("5 0 0 320 0 320 160 0\n");
  m = message_of([&] { CornerPinTrack::read(short_line); });
  EXPECT_THAT(m, HasSubstr("line 1 (frame 5): 8 values, expected 9"));
  const std::string repeated = write("5 0 0 1 0 1 1 0 1\n5 0 0 1 0 1 1 0 1\n");
  m = message_of([&] { CornerPinTrack::read(repeated); });
  EXPECT_THAT(m, HasSubstr("line 2: frame 5 is given again (first on line 1)"));
  const std::string not_a_frame = write("1 0 0 1 0 1 1 0 1\n1.5 0 0 1 0 1 1 0 1\n");
  m = message_of([&] { CornerPinTrack::read(not_a_frame); });
  EXPECT_THAT(m, HasSubstr("line 2: frame '1.5' is not a whole number"));
  EXPECT_THROW(CornerPinTrack::read(write("# nothing\n")), ValueError);
  EXPECT_THROW(CornerPinTrack::read("/nonexistent/pin.txt"), IoError);
}

TEST_F(CornerPinTest, BowTieNamesLineAndFrame) {
  const std::string p = write("1 0 0 320 0 320 160 0 160\n3 0 0 320 160 320 0 0 160\n");
  const CornerPinTrack t = CornerPinTrack::read(p);
  const std::string m = message_of([&] { t.homography(3, 320, 160, 160); });
  EXPECT_THAT(m, HasSubstr(p + "' line 2 (frame 3"));
  EXPECT_THAT(m, HasSubstr("convex"));
}

}  // namespace
}  // namespace rivulet::comp
