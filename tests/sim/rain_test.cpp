// Rain drop sizes: Marshall-Palmer mean and the flux distribution N(D) v_t(D).
#include "rivulet/sim/rain.h"

#include <cmath>

#include <gtest/gtest.h>

namespace rivulet::sim {
namespace {

TEST(Rain, LambdaAndTerminalSpeedByHand) {
  EXPECT_NEAR(marshall_palmer_lambda_per_mm(1.0), 4.1, 1e-12);
  EXPECT_NEAR(marshall_palmer_lambda_per_mm(20.0), 4.1 * std::pow(20.0, -0.21), 1e-12);
  EXPECT_NEAR(terminal_speed_m_s(2.0), 9.65 - 10.3 * std::exp(-1.2), 1e-12);  // 6.55 m/s
  EXPECT_NEAR(terminal_speed_m_s(2.0), 6.55, 0.01);  // Gunn & Kinzer: 6.49 m/s at 2 mm
  EXPECT_EQ(terminal_speed_m_s(0.0), 0.0);
}

TEST(Rain, MarshallPalmerMeanIsOneOverLambda) {
  // N(D) is exponential: over a wide range its mean diameter is 1 / Lambda.
  const double rate = 10;
  const double lambda = marshall_palmer_lambda_per_mm(rate);
  core::Rng rng({3, 0, 0, 0, core::RngPurpose::DropSize});
  double sum = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) sum += sample_marshall_palmer_m(rng, rate, 0.0, 0.05);
  EXPECT_NEAR(sum / n * 1e3, 1.0 / lambda, 0.005 / lambda * 2);
}

TEST(Rain, FluxDistributionMeanMatchesQuadrature) {
  const double rate = 20, lo = 0.2, hi = 6;  // mm
  const double lambda = marshall_palmer_lambda_per_mm(rate);
  double num = 0, den = 0;
  for (int k = 0; k < 100000; ++k) {  // midpoint rule on N(D) v_t(D)
    const double d = lo + (hi - lo) * (k + 0.5) / 100000;
    const double w = std::exp(-lambda * d) * (9.65 - 10.3 * std::exp(-0.6 * d));
    num += w * d;
    den += w;
  }
  core::Rng rng({4, 0, 0, 0, core::RngPurpose::DropSize});
  double sum = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) sum += sample_rain_diameter_m(rng, rate, lo * 1e-3, hi * 1e-3);
  EXPECT_NEAR(sum / n * 1e3, num / den, 0.01 * num / den);
  EXPECT_GT(num / den, 1.0 / lambda);  // faster big drops weigh the flux towards larger sizes
}

}  // namespace
}  // namespace rivulet::sim
