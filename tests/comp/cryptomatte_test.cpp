// Cryptomatte hashing against published MurmurHash3_x86_32 vectors and the specification's
// examples, and the per-pixel ranking of drops (coverage order, sums at most 1, holdout).
#include "rivulet/comp/cryptomatte.h"

#include <cmath>
#include <cstring>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "comp/comp_fixtures.h"

namespace rivulet::comp {
namespace {

using testing::glass;

TEST(Cryptomatte, MurmurHashMatchesPublishedVectors) {
  EXPECT_EQ(murmur3_x86_32(""), 0u);
  EXPECT_EQ(murmur3_x86_32("", 1), 0x514e28b7u);
  EXPECT_EQ(murmur3_x86_32("", 0xffffffffu), 0x81f16f39u);
  EXPECT_EQ(murmur3_x86_32("hello"), 0x248bfa47u);
  EXPECT_EQ(murmur3_x86_32("Hello, world!", 1234), 0xfaf6cdb3u);
  EXPECT_EQ(murmur3_x86_32("The quick brown fox jumps over the lazy dog"), 0x2e4ff723u);
}

TEST(Cryptomatte, IdsAreTheSpecificationsExamples) {
  // The specification's manifest example: {"bunny": "13851a76", "default": "42c9679f"}.
  EXPECT_EQ(cryptomatte_id_bits("bunny"), 0x13851a76u);
  EXPECT_EQ(cryptomatte_id_bits("default"), 0x42c9679fu);
  const float f = cryptomatte_id("bunny");
  std::uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  EXPECT_EQ(bits, 0x13851a76u);
  EXPECT_EQ(drop_name(12), "drop 12");
}

TEST(Cryptomatte, IdsNeverHaveExponentZeroOr255) {
  // Over many names some raw hashes have exponent 0 or 255: the ids never do, and differ from
  // the raw hash only in bit 23 there.
  int fixed = 0;
  for (int i = 0; i < 20000; ++i) {
    const std::string name = drop_name(static_cast<std::uint64_t>(i));
    const std::uint32_t raw = murmur3_x86_32(name), id = cryptomatte_id_bits(name);
    const std::uint32_t e_raw = (raw >> 23) & 0xff, e_id = (id >> 23) & 0xff;
    EXPECT_NE(e_id, 0u);
    EXPECT_NE(e_id, 255u);
    if (e_raw == 0 || e_raw == 255) {
      EXPECT_EQ(raw ^ id, 1u << 23);
      ++fixed;
    } else {
      EXPECT_EQ(raw, id);
    }
    EXPECT_TRUE(std::isfinite(cryptomatte_id(name)));
  }
  EXPECT_GT(fixed, 0);  // 2/256 of the names: about 156
}

TEST(Cryptomatte, MetadataNamesTheLayerByItsKey) {
  const auto meta = cryptomatte_metadata({3, 12});
  const std::string key = fmt::format("{:08x}", murmur3_x86_32("CryptoDrops")).substr(0, 7);
  ASSERT_EQ(meta.size(), 4u);
  EXPECT_EQ(meta[0].first, "cryptomatte/" + key + "/name");
  EXPECT_EQ(meta[0].second, "CryptoDrops");
  EXPECT_EQ(meta[1].second, "MurmurHash3_32");
  EXPECT_EQ(meta[2].second, "uint32_to_float32");
  const auto manifest = nlohmann::json::parse(meta[3].second);
  EXPECT_EQ(manifest.size(), 2u);
  EXPECT_EQ(manifest["drop 12"], fmt::format("{:08x}", cryptomatte_id_bits("drop 12")));
}

// A 4 x 2 AOV raster of a 0.4 x 0.2 m pane: texel column 0 holds drop 7 (coverage 1), columns
// 1-2 drop 9 at coverage 0.75, column 3 nothing.
PaneIds two_drops() {
  PaneIds ids;
  ids.width = 4;
  ids.height = 2;
  ids.pane_width_m = 0.4;
  ids.pane_height_m = 0.2;
  ids.ids = {7, 9, 9, 0, 7, 9, 9, 0};
  ids.coverage = {1, 0.75f, 0.75f, 0, 1, 0.75f, 0.75f, 0};
  return ids;
}

TEST(Cryptomatte, PixelsRankTheirDropsByCoverage) {
  // Plate 8 x 4 over the pane: 2 plate pixels per texel.
  const PaneGeometry geometry(8, 4, glass(0.4, 0.2), CameraSpec{});
  const io::PixelBox display{0, 0, 7, 3};
  const PlateCryptomatte layer = plate_cryptomatte(two_drops(), geometry, display, display);
  ASSERT_EQ(layer.drop_ids, (std::vector<std::uint64_t>{7, 9}));
  const auto at = [&](int x, int y) {
    return layer.pairs.data() + (static_cast<std::size_t>(y) * 8 + x) * PlateCryptomatte::kFloats;
  };
  EXPECT_EQ(at(1, 1)[0], cryptomatte_id("drop 7"));
  EXPECT_FLOAT_EQ(at(1, 1)[1], 1.0f);
  EXPECT_EQ(at(1, 1)[3], 0.0f);
  EXPECT_EQ(at(4, 1)[0], cryptomatte_id("drop 9"));
  EXPECT_FLOAT_EQ(at(4, 1)[1], 0.75f);
  EXPECT_EQ(at(7, 1)[1], 0.0f);  // no drop
  EXPECT_EQ(at(7, 1)[0], 0.0f);

  // 5 x 2 plate (the pane stretched over it): pixel 1 covers pane x 0.08-0.16; of its 3 x 3 samples
  // (x = 0.093, 0.12, 0.147) one column falls in texel 0 (drop 7, coverage 1) and two in texel 1
  // (drop 9, 0.75): drop 9 ranks first with 6/9 * 0.75 = 0.5, drop 7 second with 3/9.
  const PaneGeometry narrow(5, 2, glass(0.4, 0.2), CameraSpec{}, FitMode::Stretch);
  const io::PixelBox small{0, 0, 4, 1};
  const PlateCryptomatte l5 = plate_cryptomatte(two_drops(), narrow, small, small);
  const float* p = l5.pairs.data() + 1 * PlateCryptomatte::kFloats;
  EXPECT_EQ(p[0], cryptomatte_id("drop 9"));
  EXPECT_NEAR(p[1], 0.5f, 1e-6);
  EXPECT_EQ(p[2], cryptomatte_id("drop 7"));
  EXPECT_NEAR(p[3], 1.0f / 3, 1e-6);
  EXPECT_EQ(p[5], 0.0f);
  for (int x = 0; x < 5; ++x) {
    for (int y = 0; y < 2; ++y) {
      const float* q = l5.pairs.data() + (y * 5 + x) * PlateCryptomatte::kFloats;
      float sum = 0;
      for (int r = 0; r < PlateCryptomatte::kRanks; ++r) {
        sum += q[2 * r + 1];
        if (r > 0) {
          EXPECT_LE(q[2 * r + 1], q[2 * r - 1]);
        }
      }
      EXPECT_LE(sum, 1.0f + 1e-6f);
    }
  }
}

TEST(Cryptomatte, ThroughACornerPinTheDropsMoveWithThePane) {
  // The pane's 80 x 40 frame pinned at half size into (10, 5)-(50, 25) of an 80 x 40 plate; the
  // left half of the pane holds drop 7, the right half drop 9 (texel columns 0-1 and 2-3).
  const PaneGeometry geometry(80, 40, glass(0.4, 0.2), CameraSpec{}, FitMode::Stretch);
  const Homography half =
      Homography::rect_to_quad(80, 40, {Vec2(10, 25), Vec2(50, 25), Vec2(50, 5), Vec2(10, 5)});
  PaneIds ids = two_drops();
  ids.ids = {7, 7, 9, 9, 7, 7, 9, 9};
  ids.coverage.assign(8, 1.0f);
  const io::PixelBox display{0, 0, 79, 39};
  const PlateCryptomatte layer = plate_cryptomatte(ids, geometry, display, display, &half);
  const auto at = [&](int x, int y) {
    return layer.pairs.data() + (static_cast<std::size_t>(y) * 80 + x) * PlateCryptomatte::kFloats;
  };
  EXPECT_EQ(at(20, 15)[0], cryptomatte_id("drop 7"));  // left half of the pinned pane
  EXPECT_FLOAT_EQ(at(20, 15)[1], 1.0f);
  EXPECT_EQ(at(40, 15)[0], cryptomatte_id("drop 9"));  // right half
  EXPECT_EQ(at(2, 2)[1], 0.0f);                        // outside the pinned pane: no drop
  EXPECT_EQ(at(60, 15)[1], 0.0f);
}

TEST(Cryptomatte, HoldoutScalesCoverageNotIds) {
  const PaneGeometry geometry(8, 4, glass(0.4, 0.2), CameraSpec{});
  const io::PixelBox display{0, 0, 7, 3};
  PlateCryptomatte layer = plate_cryptomatte(two_drops(), geometry, display, display);
  HoldoutMatte matte{display, std::vector<float>(32, 0.25f)};
  hold_out_cryptomatte(layer, matte);
  const float* p = layer.pairs.data() + (8 + 1) * PlateCryptomatte::kFloats;
  EXPECT_EQ(p[0], cryptomatte_id("drop 7"));
  EXPECT_FLOAT_EQ(p[1], 0.75f);
}

}  // namespace
}  // namespace rivulet::comp
