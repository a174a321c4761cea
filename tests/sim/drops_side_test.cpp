// Tests of the drops' side by name: the two names both ways and the message for any other.
#include "rivulet/sim/drops_side.h"

#include <gtest/gtest.h>

#include "error_text.h"
#include "rivulet/core/error.h"

namespace rivulet::sim {
namespace {

TEST(DropsSide, NamesParseBack) {
  EXPECT_STREQ(drops_side_name(DropsSide::Far), "far");
  EXPECT_STREQ(drops_side_name(DropsSide::Near), "near");
  for (DropsSide side : {DropsSide::Far, DropsSide::Near}) {
    EXPECT_EQ(parse_drops_side(drops_side_name(side)), side);
  }
}

TEST(DropsSide, AnyOtherNameIsAValueErrorListingTheNames) {
  EXPECT_EQ(test::error_text<ValueError>([] { parse_drops_side("inside"); }),
            "drops side 'inside' is not one of: far, near");
  EXPECT_EQ(test::error_text<ValueError>([] { parse_drops_side("Far"); }),
            "drops side 'Far' is not one of: far, near");
}

}  // namespace
}  // namespace rivulet::sim
