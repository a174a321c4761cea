// Tests of the Plate struct: pixel addressing over a data window that does not start at 0,
// boxes, attribute lookup and writing metadata back into an OpenEXR header.
#include "rivulet/io/plate.h"

#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <gtest/gtest.h>

namespace rivulet::io {
namespace {

TEST(Plate, PixelsAreAddressedInImageCoordinates) {
  Plate plate;
  plate.data_window = {10, 20, 13, 22};  // 4 x 3
  plate.rgba.assign(4 * 3 * 4, 0.0f);
  plate.pixel(12, 21)[2] = 7.0f;
  // Row 1 (y = 21), column 2 (x = 12), blue: ((1 * 4) + 2) * 4 + 2.
  EXPECT_EQ(plate.rgba[26], 7.0f);
  EXPECT_EQ(plate.data_window.width(), 4);
  EXPECT_EQ(plate.data_window.height(), 3);
  EXPECT_EQ(to_string(plate.data_window), "(10 20) - (13 22)");
  EXPECT_TRUE((PixelBox{0, 0, -1, 5}).empty());
}

TEST(Plate, MetadataGoesBackIntoAHeaderOptionallyWithoutChromaticities) {
  Plate plate;
  plate.metadata.push_back({"owner", std::make_shared<Imf::StringAttribute>("a studio")});
  plate.metadata.push_back(
      {"chromaticities", std::make_shared<Imf::ChromaticitiesAttribute>(Imf::Chromaticities())});
  ASSERT_NE(plate.find_attribute("owner"), nullptr);
  EXPECT_EQ(plate.find_attribute("nope"), nullptr);
  Imf::Header with(4, 4), without(4, 4);
  with.insert("owner", Imf::StringAttribute("old"));
  copy_metadata_to(plate, with, true);
  copy_metadata_to(plate, without, false);
  EXPECT_EQ(with.typedAttribute<Imf::StringAttribute>("owner").value(), "a studio");
  EXPECT_NE(with.findTypedAttribute<Imf::ChromaticitiesAttribute>("chromaticities"), nullptr);
  EXPECT_EQ(without.findTypedAttribute<Imf::ChromaticitiesAttribute>("chromaticities"), nullptr);
}

}  // namespace
}  // namespace rivulet::io
