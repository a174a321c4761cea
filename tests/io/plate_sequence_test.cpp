// Tests of plate sequences: the Beachball 8-frame sequence frame by frame, frame lists, and the
// missing-frame policies on a made-up sequence whose frames differ in size.
#include "rivulet/io/plate_sequence.h"

#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "plate_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

using ::testing::HasSubstr;

TEST(PlateSequence, BeachballFrameByFrame) {
  RIVULET_REQUIRE_PLATES(plates);
  const PlateSequence sequence(plates + "/Beachball/singlepart.####.exr", {});
  EXPECT_THAT(sequence.frames(), ::testing::ElementsAre(1, 2, 3, 4, 5, 6, 7, 8));
  EXPECT_FALSE(sequence.single_file());
  for (int frame : {8, 1, 5}) {  // any order
    PlateSource source = PlateSource::Black;
    const Plate plate = sequence.read(frame, &source);
    EXPECT_EQ(source, PlateSource::File);
    EXPECT_EQ(plate.frame, frame);
    EXPECT_EQ(plate.path, fmt::format("{}/Beachball/singlepart.{:04d}.exr", plates, frame));
    const Plate alone = read_plate(plate.path);
    EXPECT_EQ(plate.data_window, alone.data_window);
    EXPECT_EQ(plate.display_window, (PixelBox{0, 0, 2047, 1555}));
    EXPECT_EQ(plate.rgba, alone.rgba);
  }
  PlateSequenceOptions left;
  left.read.selection.view = "left";
  const PlateSequence left_eye(plates + "/Beachball/singlepart.%04d.exr", {2, 4, 6}, left);
  EXPECT_THAT(left_eye.frames(), ::testing::ElementsAre(2, 4, 6));
  EXPECT_EQ(left_eye.read(4).view, "left");
}

// Frames 1, 2 and 4 of s.####.exr; frame f is (4 + f) pixels wide.
std::string make_gappy_sequence() {
  const auto dir = testing::temp_folder("gappy");
  for (int f : {1, 2, 4}) {
    testing::write_test_exr(fmt::format("{}/s.{:04d}.exr", dir, f), Imf::Header(4 + f, 3),
                            {"R", "G", "B"});
  }
  return dir + "/s.####.exr";
}

TEST(PlateSequence, AMissingFrameIsAnErrorNamingIt) {
  const PlateSequence sequence(make_gappy_sequence(), {1, 2, 3, 4});
  EXPECT_EQ(sequence.read(2).data_window.width(), 6);
  try {
    sequence.read(3);
    FAIL();
  } catch (const FrameError& e) {
    EXPECT_THAT(e.what(), HasSubstr("plate frame 3 is missing"));
    EXPECT_THAT(e.what(), HasSubstr("s.0003.exr"));
  }
}

TEST(PlateSequence, HoldTakesTheNearestEarlierFrame) {
  PlateSequenceOptions options;
  options.missing = MissingFrames::Hold;
  const PlateSequence sequence(make_gappy_sequence(), {0, 1, 2, 3, 4, 5, 6}, options);
  PlateSource source = PlateSource::File;
  const Plate three = sequence.read(3, &source);
  EXPECT_EQ(source, PlateSource::Held);
  EXPECT_EQ(three.frame, 3);
  EXPECT_EQ(three.data_window.width(), 6);             // frame 2
  EXPECT_EQ(sequence.read(6).data_window.width(), 8);  // frame 4
  EXPECT_EQ(sequence.read(0).data_window.width(), 5);  // nothing earlier: frame 1
  EXPECT_FLOAT_EQ(three.pixel(1, 1)[0], testing::test_value(0, 1, 1));
}

TEST(PlateSequence, BlackKeepsTheWindowsOfTheNearestFrame) {
  PlateSequenceOptions options;
  options.missing = MissingFrames::Black;
  const PlateSequence sequence(make_gappy_sequence(), {1, 2, 3, 4}, options);
  PlateSource source = PlateSource::File;
  const Plate three = sequence.read(3, &source);
  EXPECT_EQ(source, PlateSource::Black);
  EXPECT_EQ(three.data_window.width(), 6);
  for (std::size_t i = 0; i < three.rgba.size(); ++i) {
    EXPECT_EQ(three.rgba[i], i % 4 == 3 ? 1.0f : 0.0f);
  }
}

// Frames 1 and 2 at 24 fps, each with its own timecode (01:00:59:21 + frame) and rivulet/frame.
std::string make_stamped_sequence(bool with_rate) {
  const auto dir = testing::temp_folder(with_rate ? "stamped" : "stamped-no-rate");
  for (int f : {1, 2}) {
    Imf::Header header(4, 3);
    if (with_rate) header.insert("framesPerSecond", Imf::RationalAttribute(Imf::Rational(24, 1)));
    header.insert("timeCode", Imf::TimeCodeAttribute(Imf::TimeCode(1, 0, 59, 21 + f)));
    header.insert("rivulet/frame", Imf::IntAttribute(f));
    testing::write_test_exr(fmt::format("{}/t.{:04d}.exr", dir, f), header, {"R", "G", "B"});
  }
  return dir + "/t.####.exr";
}

Imf::TimeCode timecode_of(const Plate& plate) {
  const PlateAttribute* a = plate.find_attribute("timeCode");
  if (!a) return Imf::TimeCode();
  return dynamic_cast<const Imf::TimeCodeAttribute&>(*a->value).value();
}

TEST(PlateSequence, AHeldOrBlackFrameCarriesItsOwnFrameAndTimecode) {
  for (MissingFrames policy : {MissingFrames::Hold, MissingFrames::Black}) {
    PlateSequenceOptions options;
    options.missing = policy;
    const PlateSequence sequence(make_stamped_sequence(true), {1, 2, 3, 4}, options);
    const Plate four = sequence.read(4);  // frame 2 (01:00:59:23) stands in
    const Imf::TimeCode tc = timecode_of(four);
    EXPECT_EQ(tc.hours(), 1);
    EXPECT_EQ(tc.minutes(), 1);  // 01:00:59:23 + 2 frames at 24 fps = 01:01:00:01
    EXPECT_EQ(tc.seconds(), 0);
    EXPECT_EQ(tc.frame(), 1);
    const PlateAttribute* frame = four.find_attribute("rivulet/frame");
    ASSERT_NE(frame, nullptr);
    EXPECT_EQ(dynamic_cast<const Imf::IntAttribute&>(*frame->value).value(), 4);
    EXPECT_EQ(timecode_of(sequence.read(2)).frame(), 23);  // a frame on disk keeps its own
  }
}

TEST(PlateSequence, AHeldFrameWithoutARateLosesItsTimecodeRatherThanKeepAWrongOne) {
  PlateSequenceOptions options;
  options.missing = MissingFrames::Hold;
  const PlateSequence sequence(make_stamped_sequence(false), {1, 2, 3}, options);
  EXPECT_EQ(sequence.read(3).find_attribute("timeCode"), nullptr);
  EXPECT_NE(sequence.read(2).find_attribute("timeCode"), nullptr);
}

TEST(PlateSequence, NoFramesOnDiskIsAnErrorNamingThePattern) {
  const auto dir = testing::temp_folder("empty");
  try {
    PlateSequence sequence(dir + "/none.####.exr", {});
    FAIL();
  } catch (const FrameError& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.####.exr"));
  }
}

TEST(PlateSequence, ASingleFileIsOneFrame) {
  const auto dir = testing::temp_folder("single");
  testing::write_test_exr(dir + "/one.exr", Imf::Header(3, 3), {"R", "G", "B"});
  const PlateSequence sequence(dir + "/one.exr", {});
  EXPECT_TRUE(sequence.single_file());
  EXPECT_THAT(sequence.frames(), ::testing::ElementsAre(0));
  EXPECT_EQ(sequence.read(0).path, dir + "/one.exr");
}

TEST(PlateSequence, MissingFramePolicyNames) {
  EXPECT_EQ(parse_missing_frames("hold"), MissingFrames::Hold);
  EXPECT_EQ(parse_missing_frames("black"), MissingFrames::Black);
  EXPECT_EQ(to_string(MissingFrames::Error), "error");
  EXPECT_THROW(
      {
        try {
          parse_missing_frames("skip");
        } catch (const UsageError& e) {
          EXPECT_THAT(e.what(), HasSubstr("expected error, black or hold"));
          throw;
        }
      },
      UsageError);
}

}  // namespace
}  // namespace rivulet::io
