// Frame blending of water fields (thesis 13.5) against the blend worked out by hand.
#include "rivulet/comp/trails.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

using C = field::AovChannel;

// A w x h AOV frame, dry, far-side flat normals.
field::AovFrame frame(int w, int h) {
  field::AovFrame f;
  f.width = w;
  f.height = h;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  for (C c : {C::Mask, C::Thickness, C::NormalX, C::NormalY, C::NormalZ, C::Wetness}) {
    f.plane(c).assign(n, 0.0f);
  }
  f.plane(C::NormalZ).assign(n, -1.0f);
  return f;
}

std::vector<const field::AovFrame*> pointers(const std::vector<field::AovFrame>& v) {
  std::vector<const field::AovFrame*> out;
  for (const auto& f : v) out.push_back(&f);
  return out;
}

TEST(Trails, SingleFrameIsTheFrame) {
  field::AovFrame f = frame(2, 2);
  f.plane(C::Mask)[1] = 0.5f;
  f.plane(C::Thickness)[1] = 1e-3f;
  f.plane(C::Wetness)[2] = 0.3f;
  const WaterField w = blend_water(std::move(f), {}, TrailOptions{12, 0.07}, 0.02, 0.02);
  EXPECT_FLOAT_EQ(w.at(1, 0).coverage, 0.5f);
  EXPECT_FLOAT_EQ(w.at(1, 0).thickness_m, 1e-3f);
  EXPECT_FLOAT_EQ(w.at(1, 0).trail, 0.0f);
  EXPECT_FLOAT_EQ(w.at(0, 1).wetness, 0.3f);
  EXPECT_EQ(w.at(0, 0).coverage, 0.0f);
}

TEST(Trails, BlendFollowsTheThesisFormula) {
  // A drop sat on texel 0 for three frames and left it in the current (fourth) frame.
  std::vector<field::AovFrame> earlier(3, frame(1, 1));
  for (auto& f : earlier) {
    f.plane(C::Mask)[0] = 1;
    f.plane(C::Thickness)[0] = 2e-3f;
  }
  const double a = 0.07;
  const WaterField w = blend_water(frame(1, 1), pointers(earlier), TrailOptions{12, a}, 0.01, 0.01);
  // dest = dest (1 - a) + src a over 1, 1, 1, 0: ((a (1-a) + a)(1-a) + a)(1-a).
  const double expect = ((a * (1 - a) + a) * (1 - a) + a) * (1 - a);
  EXPECT_NEAR(w.at(0, 0).coverage, expect, 1e-6);
  EXPECT_FLOAT_EQ(w.at(0, 0).trail, 1.0f);
  EXPECT_NEAR(w.at(0, 0).thickness_m, 2e-3, 1e-8);  // the trail's shape at full strength
  EXPECT_NEAR(w.at(0, 0).nz, -1.0, 1e-6);
}

TEST(Trails, OnlyTheLastNFramesCount) {
  std::vector<field::AovFrame> earlier(4, frame(1, 1));
  earlier[0].plane(C::Mask)[0] = 1;  // 5 frames back including the current one
  EXPECT_EQ(blend_water(frame(1, 1), pointers(earlier), TrailOptions{4, 0.07}, 0.01, 0.01)
                .at(0, 0)
                .coverage,
            0.0f);
  EXPECT_GT(blend_water(frame(1, 1), pointers(earlier), TrailOptions{5, 0.07}, 0.01, 0.01)
                .at(0, 0)
                .coverage,
            0.0f);
}

TEST(Trails, CurrentDropsLieOverTrails) {
  std::vector<field::AovFrame> earlier(1, frame(1, 1));
  earlier[0].plane(C::Mask)[0] = 1;
  field::AovFrame cur = frame(1, 1);
  cur.plane(C::Mask)[0] = 0.5f;
  const double a = 0.5;
  const WaterField w =
      blend_water(std::move(cur), pointers(earlier), TrailOptions{2, a}, 0.01, 0.01);
  const double tm = a * (1 - a) + 0.5 * a;  // blend of 1 then 0.5
  EXPECT_NEAR(w.at(0, 0).coverage, 0.5 + 0.5 * tm, 1e-6);
  EXPECT_NEAR(w.at(0, 0).trail, 0.5 * tm / (0.5 + 0.5 * tm), 1e-6);
}

TEST(Trails, NonFiniteInputsGiveFiniteOutputs) {
  field::AovFrame f = frame(1, 1);
  f.plane(C::Mask)[0] = std::nanf("");
  f.plane(C::Thickness)[0] = INFINITY;
  const WaterField w = blend_water(std::move(f), {}, TrailOptions{1, 0.07}, 0.01, 0.01);
  EXPECT_TRUE(std::isfinite(w.at(0, 0).coverage));
  EXPECT_TRUE(std::isfinite(w.at(0, 0).thickness_m));
}

TEST(Trails, SizeMismatchAndMissingPlanesAreErrors) {
  std::vector<field::AovFrame> earlier(1, frame(2, 2));
  EXPECT_THROW(blend_water(frame(1, 1), pointers(earlier), TrailOptions{2, 0.07}, 0.01, 0.01),
               ValueError);
  field::AovFrame no_normals = frame(1, 1);
  no_normals.plane(C::NormalX).clear();
  EXPECT_THROW(blend_water(std::move(no_normals), {}, TrailOptions{1, 0.07}, 0.01, 0.01),
               ValueError);
}

}  // namespace
}  // namespace rivulet::comp
