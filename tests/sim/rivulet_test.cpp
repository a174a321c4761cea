// Rivulets (rivulet.h): Duffy & Moffatt's flux against a numerical integral of the lubrication
// flux over the parabolic cross-section, the onset the law derives, and in the simulation a
// drop fed along its path below the onset leaves no rivulet and one fed above it leaves a
// continuous rivulet of the cross-section it is fed and the width the law gives.
#include "rivulet/sim/rivulet.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "rivulet/sim/simulation.h"
#include "sim/sliding_drop.h"

namespace rivulet::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180;
constexpr double kRhoG = 998.2 * 9.80665;

// Q = integral of rho g sin(a) h^3 / (3 eta) across h(s) = (theta / w)(w^2/4 - s^2), by
// Simpson's rule over 2000 intervals.
double integrated_flow(double w, double sin_tilt, double theta) {
  const int n = 2000;
  double sum = 0;
  for (int k = 0; k <= n; ++k) {
    const double s = -0.5 * w + w * k / n;
    const double h = theta / w * (0.25 * w * w - s * s);
    const double q = kRhoG * sin_tilt * h * h * h / (3 * 1e-3);
    sum += q * (k == 0 || k == n ? 1 : (k % 2 ? 4 : 2));
  }
  return sum * (w / n) / 3;
}

TEST(Rivulet, DuffyMoffattFluxIsTheLubricationFluxOverTheCrossSection) {
  for (double w : {1e-3, 3e-3, 6e-3})
    for (double tilt : {30.0, 90.0})
      for (double theta : {10.0, 15.0, 30.0}) {
        const double s = std::sin(tilt * kDeg);
        EXPECT_NEAR(rivulet_flow_m3_s(w, s, theta * kDeg), integrated_flow(w, s, theta * kDeg),
                    1e-9 * integrated_flow(w, s, theta * kDeg));
      }
}

TEST(Rivulet, AtTheOnsetTheRivuletFlowsAsFastAsTheDrop) {
  const double theta = 15 * kDeg;
  for (double u : {0.02, 0.1, 0.4})
    for (double tilt : {30.0, 90.0}) {
      const double s = std::sin(tilt * kDeg);
      const double lambda = rivulet_onset_section_m2(u, s, theta);
      const double w = rivulet_width_m(lambda, theta);
      EXPECT_NEAR(theta * w * w / 6, lambda, 1e-12 * lambda);  // A = theta w^2 / 6
      // its mean speed, from the integrated flux over the section
      EXPECT_NEAR(integrated_flow(w, s, theta) / lambda, u, 1e-6 * u);
      EXPECT_NEAR(rivulet_onset_flow_m3_s(u, s, theta), lambda * u, 1e-12 * lambda * u);
    }
  // the figures rivulet.h states for a window: 0.1 m/s needs 45.5 uL/s, 3.23 mm, 0.211 mm crest
  const double lambda = rivulet_onset_section_m2(0.1, 1.0, theta);
  EXPECT_NEAR(lambda * 0.1 * 1e9, 45.52, 0.05);
  EXPECT_NEAR(rivulet_width_m(lambda, theta) * 1e3, 3.230, 0.005);
  EXPECT_NEAR(theta * rivulet_width_m(lambda, theta) / 4 * 1e3, 0.2114, 0.0005);
  EXPECT_TRUE(std::isinf(rivulet_onset_section_m2(0.1, 0.0, theta)));  // a flat pane: never
  // a drop 5 mm wide: the stripe must be as wide as it, theta w^2 / 6 = 1.09 uL per mm
  EXPECT_NEAR(rivulet_onset_section_m2(0.1, 1.0, theta, 5e-3), theta * 25e-6 / 6, 1e-15);
  EXPECT_NEAR(rivulet_width_m(rivulet_onset_section_m2(0.1, 1.0, theta, 5e-3), theta), 5e-3, 1e-12);
}

// Puts `film`'s tiles on `sim`'s glass (through its state, as a checkpoint would).
void lay_film(Simulation& sim, const FilmLayer& film) {
  SimState state = sim.snapshot();
  for (const FilmLayer::Tile& t : film.tiles()) {
    state.film_tiles.push_back(t.tile_col);
    state.film_tiles.push_back(t.tile_row);
    state.film_texels.insert(state.film_texels.end(), t.texels, t.texels + FilmLayer::kTileTexels);
  }
  sim.restore(state);
}

// A 20 uL drop runs down a window at its terminal speed U along a film stripe 4 mm wide laid
// `feed` times lambda* / 4 mm thick, so it is fed that share of the onset per metre (lambda* for
// U and the drop's own width, which the model gives it running on dry glass).
struct FedRun {
  double speed_m_s = 0, onset_m2 = 0;
  std::vector<double> section_m2, width_m, crest_m;  // per film row behind the drop
};

SimParams window_with_a_running_drop(double u) {
  SimParams p;
  p.pane = {0.04, 0.4, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.meander = 0;  // straight down the stripe
  p.surface.film_m = 0;   // no Kaneda trail: all the water behind it is the rivulet's
  p.surface.trail_min_m3 = 0;
  p.surface.film_texel_m = 0.25e-3;
  p.environment.humidity = 1.0;
  p.drops = {{0.02, 0.385, 20e-9, 0, -u}};
  return p;
}

// The running drop's own footprint width (the model's w), from a run on dry glass.
double running_width_m(double u) {
  Simulation sim(window_with_a_running_drop(u));
  sim.step_frame();
  const Droplet& d = sim.drops().front();
  return 2 * sim.base_radius_m(d) * footprint_half_width(d.shape);
}

FedRun run_fed(double feed) {
  const double u = testing::window_terminal_speed(20e-9);
  FedRun out;
  out.speed_m_s = u;
  out.onset_m2 = rivulet_onset_section_m2(u, 1.0, 15 * kDeg, running_width_m(u));
  const double stripe_w = 4e-3, thickness = feed * out.onset_m2 / stripe_w;
  const SimParams p = window_with_a_running_drop(u);
  Simulation sim(p);
  FilmLayer stripe(p.pane.width_m, p.pane.height_m, p.surface.film_texel_m);
  stripe.deposit_band(0.02, 0.395, 0.02, 0.0, 0.5 * stripe_w, thickness, 1.0);  // from above it
  lay_film(sim, stripe);
  // run until the drop is below y = 0.1
  for (int f = 0; f < 200 && !sim.drops().empty(); ++f) {
    sim.step_frame();
    const auto big = std::max_element(
        sim.drops().begin(), sim.drops().end(),
        [](const Droplet& a, const Droplet& b) { return a.volume_m3 < b.volume_m3; });
    if (big->y_m < 0.1) break;
  }
  const FilmLayer& film = sim.film();
  const double t = film.texel_m();
  for (int j = static_cast<int>(0.15 / t); j < static_cast<int>(0.3 / t); ++j) {
    double section = 0, crest = 0;
    int wet = 0;
    for (int i = 0; i < film.cols(); ++i) {
      const double h = film.at(i, j);
      section += h * t;
      crest = std::max(crest, h);
      wet += h > 0 ? 1 : 0;
    }
    out.section_m2.push_back(section);
    out.width_m.push_back(wet * t);
    out.crest_m.push_back(crest);
  }
  return out;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Within the stated tolerance: fed 0.9 lambda* it leaves nothing behind it, fed 1.4 and 2 times
// that it leaves a continuous rivulet holding what it is fed, as wide as Duffy & Moffatt's
// rivulet of that cross-section at the receding angle, with its crest. (The onset in the
// simulation lies between 1.2 and 1.4 lambda*: fed, the drop grows before its tail turns into a
// rivulet, and lambda* grows with the square of its width.)
TEST(Rivulet, BelowTheOnsetTheFedDropLeavesNoRivulet) {
  const FedRun r = run_fed(0.9);
  ASSERT_GT(r.speed_m_s, 0.1);
  // it took the stripe up and left nothing behind (no trail: film_um 0)
  EXPECT_EQ(*std::max_element(r.crest_m.begin(), r.crest_m.end()), 0.0);
}

TEST(Rivulet, AboveTheOnsetTheFedDropLeavesARivuletOfTheLawsWidth) {
  for (const double feed : {1.4, 2.0}) {
    const FedRun r = run_fed(feed);
    const double lambda = feed * r.onset_m2;  // what it is fed per metre
    const double theta = 15 * kDeg;
    const double w = rivulet_width_m(lambda, theta);
    // continuous, and it passes on what it is fed: every row behind it holds that
    EXPECT_NEAR(*std::min_element(r.section_m2.begin(), r.section_m2.end()), lambda, 0.02 * lambda)
        << feed;
    EXPECT_NEAR(*std::max_element(r.section_m2.begin(), r.section_m2.end()), lambda, 0.02 * lambda)
        << feed;
    // the law's width (wet texels: the parabola's last, thinnest texels may round to none)
    EXPECT_NEAR(median(r.width_m), w, 0.05 * w + 0.25e-3) << feed;
    EXPECT_NEAR(median(r.crest_m), theta * w / 4, 0.05 * theta * w / 4) << feed;
  }
}

// The thesis's wetness rule on a rivulet: a drop started 3 mm beside one (a stripe laid as the
// law's cross-section, 4 mm wide) steers onto it and runs down it; on dry glass it runs straight
// down.
double offset_after_run(bool with_rivulet) {
  SimParams p;
  p.pane = {0.04, 0.4, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.surface.film_texel_m = 0.25e-3;
  p.environment.humidity = 1.0;
  const double u = testing::window_terminal_speed(20e-9);
  p.drops = {{0.023, 0.385, 20e-9, 0, -u}};
  Simulation sim(p);
  if (with_rivulet) {
    FilmLayer rivulet(p.pane.width_m, p.pane.height_m, p.surface.film_texel_m);
    const double lambda = rivulet_onset_section_m2(u, 1.0, 15 * kDeg);
    const double half_w = 0.5 * rivulet_width_m(lambda, 15 * kDeg);
    rivulet.pass_on_band(0.02, 0.395, 0.02, 0.0, half_w, half_w, lambda * 0.395);
    lay_film(sim, rivulet);
  }
  for (int f = 0; f < 200 && sim.drops().front().y_m > 0.15; ++f) sim.step_frame();
  return std::abs(sim.drops().front().x_m - 0.02);
}

TEST(Rivulet, LaterDropsFollowIt) {
  EXPECT_NEAR(offset_after_run(false), 0.003, 0.0005);  // straight down the dry glass
  // onto it: its centre moved to within half the start, inside the rivulet's 2 mm half-width
  EXPECT_LT(offset_after_run(true), 0.0015);
}

// A rivulet no drop feeds thins by evaporation; once its thickest texel in a film tile is below
// surface.film_bead_um it dewets into a row of small drops along its line, one a tile (4 mm at
// the default 0.5 mm texels), and its water is all accounted for.
TEST(Rivulet, AThinningRivuletBeadsIntoARowOfDrops) {
  SimParams p;
  p.pane = {0.044, 0.1, 90, DropsSide::Far, 0.005};
  p.surface.heterogeneity = 0;
  p.environment.humidity = 0.5;
  Simulation sim(p);
  FilmLayer rivulet(p.pane.width_m, p.pane.height_m, p.surface.film_texel_m);
  // 3 mm wide, about 2.4 um on its crest (a section of 2/3 crest x width), centred in a column
  // of tiles (x = 20..24 mm)
  rivulet.pass_on_band(0.022, 0.094, 0.022, 0.006, 1.5e-3, 1.5e-3, 2.0 / 3 * 2.4e-6 * 3e-3 * 0.088);
  const double laid_m3 = rivulet.volume_m3();
  lay_film(sim, rivulet);
  for (int f = 0; f < 2400 && sim.drops().empty(); ++f) sim.step_frame();
  ASSERT_FALSE(sim.drops().empty());
  std::vector<double> ys;
  for (const Droplet& d : sim.drops()) {
    EXPECT_NEAR(d.x_m, 0.022, 0.5e-3);  // on its line
    ys.push_back(d.y_m);
  }
  std::sort(ys.begin(), ys.end());
  EXPECT_GE(ys.size(), 18u);  // the 88 mm stripe spans 22 or 23 rows of tiles
  EXPECT_LE(ys.size(), 23u);
  for (std::size_t k = 1; k < ys.size(); ++k) EXPECT_NEAR(ys[k] - ys[k - 1], 4e-3, 1e-3) << k;
  const WaterBudget& b = sim.budget();
  double drops_m3 = 0;
  for (const Droplet& d : sim.drops()) drops_m3 += d.volume_m3;
  EXPECT_NEAR(drops_m3 + sim.film().volume_m3() + b.evaporated_m3 + b.removed_m3, laid_m3,
              1e-6 * laid_m3);
}

}  // namespace
}  // namespace rivulet::sim
