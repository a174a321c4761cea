// Tests of contact sheets: grid size and where each frame's thumbnail lands.
#include "rivulet/io/contact_sheet.h"

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::io {
namespace {

TEST(ContactSheet, ThumbnailsFillTheGridInOrder) {
  ContactSheet sheet(2, 32);
  for (float v : {0.2f, 0.5f, 0.8f}) {
    RgbaImage frame;
    frame.width = 64;
    frame.height = 32;
    frame.rgba.assign(64 * 32 * 4, v);
    sheet.add(frame, "");
  }
  const RgbaImage out = sheet.compose();
  const int gap = 2;  // max(2, 32 / 16)
  EXPECT_EQ(out.width, 2 * 32 + 3 * gap);
  EXPECT_EQ(out.height, 2 * 16 + 3 * gap);
  EXPECT_NEAR(out.pixel(gap + 16, gap + 8)[0], 0.2f, 1e-6);
  EXPECT_NEAR(out.pixel(2 * gap + 32 + 16, gap + 8)[0], 0.5f, 1e-6);
  EXPECT_NEAR(out.pixel(gap + 16, 2 * gap + 16 + 8)[0], 0.8f, 1e-6);
  EXPECT_NEAR(out.pixel(2 * gap + 32 + 16, 2 * gap + 16 + 8)[0], 0.05f, 1e-6);  // empty cell
}

TEST(ContactSheet, AnEmptySheetIsAnError) {
  EXPECT_THROW(ContactSheet(4, 64).compose(), ValueError);
}

}  // namespace
}  // namespace rivulet::io
