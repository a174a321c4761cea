// Tests of the comp's layer names (layer_names.h): each name sets its own layer, empty names are
// skipped, an unknown name is refused with the option and the valid names.
#include "rivulet/comp/layer_names.h"

#include <gtest/gtest.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {
namespace {

TEST(LayerNames, EachNameSetsItsLayerOnly) {
  const LayerSet none = parse_layer_names({}, "--layers");
  EXPECT_FALSE(none.drops || none.trails || none.stmap || none.motion || none.cryptomatte);
  const LayerSet motion = parse_layer_names({"motion", ""}, "--layers");
  EXPECT_TRUE(motion.motion);
  EXPECT_FALSE(motion.drops || motion.trails || motion.stmap || motion.cryptomatte);
  const LayerSet all =
      parse_layer_names({"cryptomatte", "stmap", "trails", "drops", "motion"}, "layers");
  EXPECT_TRUE(all.drops && all.trails && all.stmap && all.motion && all.cryptomatte);
  EXPECT_EQ(layer_names().size(), 5u);
}

TEST(LayerNames, UnknownNameListsTheValidOnes) {
  try {
    parse_layer_names({"drops", "Drops"}, "--layers");
    FAIL() << "no error";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(),
                 "--layers: unknown layer 'Drops' (valid: drops, trails, stmap, motion, "
                 "cryptomatte)");
  }
}

}  // namespace
}  // namespace rivulet::comp
