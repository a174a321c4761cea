// Whole-command tests of option values that were echoed badly or let through: a bound printed as
// DBL_MAX's 309 digits, NaN accepted where a number from 0 up is asked for.
#include <string>

#include <gtest/gtest.h>

#include "shell_run.h"

namespace {

using rivulet::test::run_shell;
using rivulet::test::TempDir;

TEST(OptionValues, ANumberFromZeroUpNamesTheValueAndTheBoundOnly) {
  const TempDir dir("option-values");
  const std::string comp =
      "rivulet comp --plate p.exr --plate-colorspace ACEScg --aov a.exr --out o.exr ";
  auto r = run_shell(comp + "--film-blur-px -1", dir.path());
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("rivulet ERROR: --film-blur-px: -1 is not a finite number >= 0"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("1797693134862315"), std::string::npos) << r.output;
  r = run_shell(comp + "--film-blur-px nan", dir.path());
  EXPECT_NE(r.output.find("--film-blur-px: nan is not a finite number >= 0"), std::string::npos)
      << r.output;
  r = run_shell(comp + "--focal-mm 0", dir.path());
  EXPECT_NE(r.output.find("--focal-mm: 0 is not a finite number > 0"), std::string::npos)
      << r.output;
}

}  // namespace
