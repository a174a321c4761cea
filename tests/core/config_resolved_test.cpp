// Tests of the resolved config's canonical YAML (sorted, defaults included, round trip) and its
// FNV-1a 64 hash.
#include <cstdint>
#include <cstdio>

#include <gtest/gtest.h>

#include "config_test_util.h"

namespace rivulet::core {
namespace {

using namespace rivulet::core::test;

TEST(ResolvedConfigText, SortedWithDefaultsAndRoundTrips) {
  const ResolvedConfig c = resolve(
      "seed: 3\nrain: {rate_mm_h: [[1, 0.1], [5, 2]]}\n"
      "drops: [{volume_ul: 2.5}]\nsurface: {affinity_map: \"null\"}\n");
  const std::string text = c.to_yaml();
  EXPECT_EQ(text,
            "air:\n"
            "  humidity: 0.5\n"
            "drops:\n"
            "  - volume_ul: 2.5\n"
            "pane:\n"
            "  drops_side: far\n"
            "  glass_thickness_mm: 5\n"
            "  size_m: [1, 0.8]\n"
            "  tilt_deg: 90\n"
            "rain:\n"
            "  rate_mm_h: [[1, 0.1], [5, 2]]\n"
            "seed: 3\n"
            "surface:\n"
            "  advancing_deg: 40\n"
            "  affinity_map: \"null\"\n"
            "  receding_deg: 20\n"
            "vdb:\n"
            "  enabled: false\n"
            "wind:\n"
            "  velocity_m_s: [0, 0]\n");
  const ResolvedConfig again = test_schema().resolve(Config::load_string(text, "again", {}));
  EXPECT_EQ(again.to_yaml(), text);
  EXPECT_EQ(again.string("surface.affinity_map"), "null");
  EXPECT_EQ(again.hash(), c.hash());
}

TEST(ResolvedConfigText, HashIsFnv1a64OfTheText) {
  const ResolvedConfig c = resolve("seed: 3\n");
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const unsigned char ch : c.to_yaml()) h = (h ^ ch) * 0x100000001b3ull;
  char expected[17];
  std::snprintf(expected, sizeof expected, "%016llx", static_cast<unsigned long long>(h));
  EXPECT_EQ(c.hash(), expected);
  EXPECT_EQ(c.hash().size(), 16u);
  EXPECT_NE(resolve("seed: 4\n").hash(), c.hash());
  // The same values written differently resolve to the same text and hash.
  EXPECT_EQ(resolve("seed: 3\npane: {tilt_deg: 9.0e1}\n").hash(), c.hash());
}

}  // namespace
}  // namespace rivulet::core
