// Frame blending of water fields (thesis 13.5) against the blend worked out by hand.
#include "rivulet/comp/trails.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

struct Planes {
  std::vector<float> mask, h, nx, ny, nz, wet;
  explicit Planes(int n) : mask(n, 0), h(n, 0), nx(n, 0), ny(n, 0), nz(n, -1), wet(n, 0) {}
  WaterPlanes view(int w, int hgt) const {
    return {w, hgt, mask.data(), h.data(), nx.data(), ny.data(), nz.data(), wet.data()};
  }
};

TEST(Trails, SingleFrameIsTheFrame) {
  Planes p(4);
  p.mask[1] = 0.5f;
  p.h[1] = 1e-3f;
  p.wet[2] = 0.3f;
  const WaterField f = blend_water({p.view(2, 2)}, TrailOptions{12, 0.07}, 0.02, 0.02);
  EXPECT_FLOAT_EQ(f.at(1, 0).coverage, 0.5f);
  EXPECT_FLOAT_EQ(f.at(1, 0).thickness_m, 1e-3f);
  EXPECT_FLOAT_EQ(f.at(1, 0).trail, 0.0f);
  EXPECT_FLOAT_EQ(f.at(0, 1).wetness, 0.3f);
  EXPECT_EQ(f.at(0, 0).coverage, 0.0f);
}

TEST(Trails, BlendFollowsTheThesisFormula) {
  // A drop sat on texel 0 for three frames and left it in the current (fourth) frame.
  std::vector<Planes> frames(4, Planes(1));
  for (int f = 0; f < 3; ++f) {
    frames[static_cast<std::size_t>(f)].mask[0] = 1;
    frames[static_cast<std::size_t>(f)].h[0] = 2e-3f;
  }
  std::vector<WaterPlanes> views;
  for (const Planes& p : frames) views.push_back(p.view(1, 1));
  const double a = 0.07;
  const WaterField f = blend_water(views, TrailOptions{12, a}, 0.01, 0.01);
  // dest = dest (1 - a) + src a over 1, 1, 1, 0: ((a (1-a) + a)(1-a) + a)(1-a).
  const double expect = ((a * (1 - a) + a) * (1 - a) + a) * (1 - a);
  EXPECT_NEAR(f.at(0, 0).coverage, expect, 1e-6);
  EXPECT_FLOAT_EQ(f.at(0, 0).trail, 1.0f);
  EXPECT_NEAR(f.at(0, 0).thickness_m, 2e-3, 1e-8);  // the trail's shape at full strength
  EXPECT_NEAR(f.at(0, 0).nz, -1.0, 1e-6);
}

TEST(Trails, OnlyTheLastNFramesCount) {
  std::vector<Planes> frames(5, Planes(1));
  frames[0].mask[0] = 1;  // outside a 4-frame window
  std::vector<WaterPlanes> views;
  for (const Planes& p : frames) views.push_back(p.view(1, 1));
  EXPECT_EQ(blend_water(views, TrailOptions{4, 0.07}, 0.01, 0.01).at(0, 0).coverage, 0.0f);
  EXPECT_GT(blend_water(views, TrailOptions{5, 0.07}, 0.01, 0.01).at(0, 0).coverage, 0.0f);
}

TEST(Trails, CurrentDropsLieOverTrails) {
  std::vector<Planes> frames(2, Planes(1));
  frames[0].mask[0] = 1;
  frames[1].mask[0] = 0.5f;
  std::vector<WaterPlanes> views = {frames[0].view(1, 1), frames[1].view(1, 1)};
  const double a = 0.5;
  const WaterField f = blend_water(views, TrailOptions{2, a}, 0.01, 0.01);
  const double tm = (a) * (1 - a) + 0.5 * a;  // blend of 1 then 0.5
  EXPECT_NEAR(f.at(0, 0).coverage, 0.5 + 0.5 * tm, 1e-6);
  EXPECT_NEAR(f.at(0, 0).trail, 0.5 * tm / (0.5 + 0.5 * tm), 1e-6);
}

TEST(Trails, NonFiniteInputsGiveFiniteOutputs) {
  Planes p(1);
  p.mask[0] = std::nanf("");
  p.h[0] = INFINITY;
  const WaterField f = blend_water({p.view(1, 1)}, TrailOptions{1, 0.07}, 0.01, 0.01);
  EXPECT_TRUE(std::isfinite(f.at(0, 0).coverage));
  EXPECT_TRUE(std::isfinite(f.at(0, 0).thickness_m));
}

TEST(Trails, SizeMismatchIsAnError) {
  Planes a(1), b(4);
  EXPECT_THROW(blend_water({a.view(1, 1), b.view(2, 2)}, TrailOptions{2, 0.07}, 0.01, 0.01),
               ValueError);
}

}  // namespace
}  // namespace rivulet::comp
