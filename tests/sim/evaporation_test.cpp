// Evaporation (Hu & Larson 2002): vapour values at 20 C, and a 10 um film lasting about a
// minute at 50 % relative humidity.
#include "rivulet/sim/evaporation.h"

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {
namespace {

TEST(Evaporation, VapourAt20C) {
  EXPECT_NEAR(saturation_vapour_pressure_Pa(20), 2339, 3);  // tables: 2.339 kPa
  EXPECT_NEAR(saturated_vapour_density_kg_m3(20), 0.01729, 0.0001);
  EXPECT_NEAR(vapour_diffusivity_m2_s(20), 2.5e-5, 1e-9);
  EXPECT_EQ(evaporation_drive_kg_m_s(1.0, 20), 0.0);
}

TEST(Evaporation, HuLarsonByHand) {
  // a = 1 mm, theta = pi/2: pi a D (1-H) c_v (0.27 (pi/2)^2 + 1.30)
  const double drive = 2.5e-5 * 0.5 * 0.017292;
  const double expected = 3.14159265358979 * 1e-3 * drive * (0.27 * 2.4674011 + 1.30);
  EXPECT_NEAR(drop_evaporation_kg_s(1e-3, 1.5707963, evaporation_drive_kg_m_s(0.5, 20)), expected,
              expected * 2e-3);
}

TEST(Evaporation, TenMicronFilmLastsAboutAMinute) {
  const double flux = film_evaporation_kg_m2_s(evaporation_drive_kg_m_s(0.5, 20));
  const double lifetime_s = 10e-6 * 998.2 / flux;
  EXPECT_GT(lifetime_s, 40);
  EXPECT_LT(lifetime_s, 150);
  // and the simulation's film follows it: a uniform 10 um film is gone between 0.9 and 1.1 of it
  SimParams p;
  p.pane = {0.1, 0.1, 90, DropsSide::Far, 0.005};
  p.time = {10, 1, 1, 0};
  p.surface.film_bead_m = 0;  // thinning, not beading
  Simulation sim(p);
  SimState s = sim.snapshot();
  const FilmLayer& film = sim.film();
  for (int tj = 0; tj < film.tile_rows(); ++tj) {
    for (int ti = 0; ti < film.tile_cols(); ++ti) {
      s.film_tiles.push_back(ti);
      s.film_tiles.push_back(tj);
      s.film_texels.insert(s.film_texels.end(), FilmLayer::kTileTexels,
                           static_cast<FilmLayer::Units>(10e-6 / FilmLayer::kUnit_m));
    }
  }
  sim.restore(s);
  const double start_m3 = sim.film().volume_m3();
  EXPECT_NEAR(start_m3, 1e-7, 1e-12);  // 10 um over 0.1 m x 0.1 m
  sim.advance_to(static_cast<std::int64_t>(lifetime_s * 10 * 0.9));
  EXPECT_GT(sim.film().volume_m3(), 0);
  sim.advance_to(static_cast<std::int64_t>(lifetime_s * 10 * 1.1));
  EXPECT_EQ(sim.film().volume_m3(), 0);
  EXPECT_EQ(sim.film().summed_volume_m3(), 0);
  EXPECT_EQ(sim.film().stored_texels(), 0u);  // dry tiles are let go
  EXPECT_NEAR(sim.budget().evaporated_m3, start_m3, 1e-20);
}

}  // namespace
}  // namespace rivulet::sim
