// Wind: air velocity sources and the cap's frontal area for drag.
#include "rivulet/sim/wind.h"

#include <cmath>

#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Wind, FrontalAreaOfAHemisphereIsHalfADisc) {
  EXPECT_NEAR(cap_frontal_area_m2(2e-3, kPi / 2), kPi * 4e-6 / 2, 1e-15);
  // a flat cap's segment is nearly a parabola: 2/3 * (2a) * h with h = a tan(theta/2)
  EXPECT_NEAR(cap_frontal_area_m2(2e-3, 0.05), 4.0 / 3 * 2e-3 * 2e-3 * std::tan(0.025), 1e-10);
}

TEST(Wind, VectorTargetAndFlowMapAdd) {
  WindParams w;
  w.vector_m_s = core::AnimatedVec2(core::Animated({{1, 0}, {11, 10}}), core::Animated(0.0));
  Map2D none;
  EXPECT_NEAR(wind_velocity_m_s(w, none, 1, 1, 0.5, 0.5, 6).x, 5.0, 1e-12);  // keys linear
  w.vector_m_s = core::AnimatedVec2(0, 0);
  w.has_target = true;
  w.target_x_m = 0.5;
  w.target_y_m = 1.5;  // straight up from (0.5, 0.5)
  w.target_speed_m_s = 3;
  const Vec2 u = wind_velocity_m_s(w, none, 1, 1, 0.5, 0.5, 1);
  EXPECT_NEAR(u.x, 0, 1e-12);
  EXPECT_NEAR(u.y, 3, 1e-12);
  w.has_target = false;
  Map2D flow;
  flow.width = flow.height = 1;
  flow.channels = 2;
  flow.values = {0.75f, 0.5f};
  w.flow_scale_m_s = 4;
  EXPECT_NEAR(wind_velocity_m_s(w, flow, 1, 1, 0.5, 0.5, 1).x, 2.0, 1e-6);
}

TEST(Wind, AFlowMapNeedsTwoChannels) {
  Map2D grey;
  grey.width = grey.height = 1;
  grey.values = {0.5f};
  EXPECT_EQ(test::error_text<ValueError>([&] { check_flow_map(grey); }),
            "has 1 channel; a flow map needs 2 (air velocity x, y)");
  Map2D rg = grey;
  rg.channels = 2;
  rg.values = {0.5f, 0.5f};
  EXPECT_EQ(test::error_text<ValueError>([&] { check_flow_map(rg); }), "no error");
  EXPECT_EQ(test::error_text<ValueError>([] { check_flow_map(Map2D{}); }), "no error");
}

TEST(Wind, DragDampingByHand) {
  // 1/2 rho C_d A |u - v| = 0.5 * 1.204 * 0.8 * 1e-5 * 5
  EXPECT_NEAR(drag_damping_kg_s(1e-5, 0.8, {3, 4}), 0.5 * 1.204 * 0.8 * 1e-5 * 5, 1e-18);
}

}  // namespace
}  // namespace rivulet::sim
