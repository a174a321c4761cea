// Snell and Fresnel against hand calculations.
#include "rivulet/comp/optics/optics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::comp {
namespace {

TEST(Optics, SnellAnglesMatchSinRatio) {
  const double theta_i = 30.0 * M_PI / 180.0;
  const Vec3 d(std::sin(theta_i), 0, -std::cos(theta_i));
  const auto t = refract(d, Vec3(0, 0, 1), kIorAir, kIorGlass);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(t->x, std::sin(theta_i) / kIorGlass, 1e-12);  // sin(theta_t) = 0.5 / 1.52
  EXPECT_LT(t->z, 0);
  EXPECT_NEAR(t->length(), 1.0, 1e-12);
}

TEST(Optics, NormalFacingAwayIsFlipped) {
  const Vec3 d = Vec3(0.3, 0.1, -1).normalized();
  const auto a = refract(d, Vec3(0, 0, 1), 1.0, 1.333);
  const auto b = refract(d, Vec3(0, 0, -1), 1.0, 1.333);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR((*a - *b).length(), 0.0, 1e-12);
}

TEST(Optics, TotalInternalReflectionPastCriticalAngle) {
  const double critical = std::asin(1.0 / kIorWater);  // 48.6 degrees
  const Vec3 past(std::sin(critical + 0.01), 0, -std::cos(critical + 0.01));
  const Vec3 before(std::sin(critical - 0.01), 0, -std::cos(critical - 0.01));
  EXPECT_FALSE(refract(past, Vec3(0, 0, 1), kIorWater, kIorAir).has_value());
  EXPECT_TRUE(refract(before, Vec3(0, 0, 1), kIorWater, kIorAir).has_value());
  EXPECT_DOUBLE_EQ(fresnel_reflectance(past, Vec3(0, 0, 1), kIorWater, kIorAir), 1.0);
}

TEST(Optics, FresnelAtNormalIncidence) {
  // ((n1 - n2) / (n1 + n2))^2: 0.0426 for air/glass.
  const double r = fresnel_reflectance(Vec3(0, 0, -1), Vec3(0, 0, 1), 1.0, 1.52);
  EXPECT_NEAR(r, std::pow(0.52 / 2.52, 2), 1e-12);
}

TEST(Optics, FresnelAtBrewsterHasNoPComponent) {
  const double brewster = std::atan(1.52);
  const Vec3 d(std::sin(brewster), 0, -std::cos(brewster));
  const double cos_t = std::sqrt(1 - std::pow(std::sin(brewster) / 1.52, 2));
  const double ci = std::cos(brewster);
  const double rs = (ci - 1.52 * cos_t) / (ci + 1.52 * cos_t);
  EXPECT_NEAR(fresnel_reflectance(d, Vec3(0, 0, 1), 1.0, 1.52), 0.5 * rs * rs, 1e-12);
}

TEST(Optics, ReflectMirrors) {
  const Vec3 r = reflect(Vec3(1, 0, -1).normalized(), Vec3(0, 0, 1));
  EXPECT_NEAR(r.x, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r.z, std::sqrt(0.5), 1e-12);
}

}  // namespace
}  // namespace rivulet::comp
