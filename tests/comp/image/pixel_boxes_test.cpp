// Pixel boxes with inclusive corners, as OpenEXR's windows: sizes, union, intersection,
// containment and blank images, checked on boxes worked out by hand.
#include "rivulet/comp/image/pixel_boxes.h"

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

TEST(PixelBoxes, InclusiveCornersGiveTheSize) {
  const io::PixelBox b{-2, 3, 7, 3};
  EXPECT_EQ(box_width(b), 10);
  EXPECT_EQ(box_height(b), 1);
  EXPECT_TRUE(io::PixelBox{}.empty());
}

TEST(PixelBoxes, UnionAndIntersection) {
  const io::PixelBox a{0, 0, 9, 9}, b{5, -4, 20, 6};
  EXPECT_EQ(united(a, b), (io::PixelBox{0, -4, 20, 9}));
  EXPECT_EQ(intersected(a, b), (io::PixelBox{5, 0, 9, 6}));
  EXPECT_EQ(united(a, io::PixelBox{}), a);  // an empty box adds nothing
  EXPECT_TRUE(intersected(a, io::PixelBox{10, 10, 12, 12}).empty());
}

TEST(PixelBoxes, Containment) {
  const io::PixelBox a{0, 0, 9, 9};
  EXPECT_TRUE(contains(a, 9, 0));
  EXPECT_FALSE(contains(a, 10, 0));
  EXPECT_TRUE(contains(a, io::PixelBox{2, 2, 9, 9}));
  EXPECT_FALSE(contains(a, io::PixelBox{2, 2, 10, 9}));
  EXPECT_TRUE(contains(a, io::PixelBox{}));
}

TEST(PixelBoxes, BlankImageIsTransparentBlackOverTheDataWindow) {
  const io::Plate img = blank_image({0, 0, 99, 49}, {10, 5, 19, 7});
  EXPECT_EQ(img.rgba.size(), 10u * 3 * 4);
  EXPECT_TRUE(img.has_alpha);
  EXPECT_TRUE(img.premultiplied);
  EXPECT_EQ(img.pixel(19, 7) - img.rgba.data(), (2 * 10 + 9) * 4);
  for (float v : img.rgba) EXPECT_EQ(v, 0.0f);
}

}  // namespace
}  // namespace rivulet::comp
