// Tests of OCIO config discovery: --ocio beats $OCIO beats the project config.
#include "rivulet/color/config_discovery.h"

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "color_test_support.h"
#include "rivulet/core/error.h"

namespace rivulet::color {
namespace {

using ::testing::HasSubstr;

// Sets or unsets $OCIO for one test and restores it afterwards.
class ScopedOcioEnv {
 public:
  explicit ScopedOcioEnv(const char* value) {
    if (const char* old = std::getenv("OCIO")) old_ = old, had_ = true;
    if (value)
      setenv("OCIO", value, 1);
    else
      unsetenv("OCIO");
  }
  ~ScopedOcioEnv() {
    if (had_)
      setenv("OCIO", old_.c_str(), 1);
    else
      unsetenv("OCIO");
  }

 private:
  std::string old_;
  bool had_ = false;
};

TEST(ConfigDiscovery, WithoutOcioTheProjectConfigOfTheSourceTreeIsUsed) {
  ScopedOcioEnv env(nullptr);
  const auto choice = find_config();
  EXPECT_EQ(choice.source, ConfigSource::Project);
  EXPECT_EQ(std::filesystem::canonical(choice.path),
            std::filesystem::canonical(testing::project_config_path()));
}

TEST(ConfigDiscovery, CandidatesIncludeSourceAndInstalledConfigs) {
  const auto candidates = project_config_candidates();
  EXPECT_THAT(candidates,
              ::testing::Contains(std::string(RIVULET_SOURCE_CONFIG_DIR) + "/ocio/config.ocio"));
  EXPECT_THAT(candidates,
              ::testing::Contains(std::string(RIVULET_INSTALL_CONFIG_DIR) + "/ocio/config.ocio"));
}

TEST(ConfigDiscovery, OcioEnvironmentVariableWins) {
  const std::string other = ::testing::TempDir() + "/other.ocio";
  std::filesystem::copy_file(testing::project_config_path(), other,
                             std::filesystem::copy_options::overwrite_existing);
  ScopedOcioEnv env(other.c_str());
  const auto choice = find_config();
  EXPECT_EQ(choice.path, other);
  EXPECT_EQ(choice.source, ConfigSource::Environment);
  EXPECT_EQ(choice.describe(), "$OCIO");
}

TEST(ConfigDiscovery, ExplicitPathBeatsTheEnvironment) {
  ScopedOcioEnv env("/nonexistent/env.ocio");
  const auto choice = find_config(testing::project_config_path());
  EXPECT_EQ(choice.source, ConfigSource::CommandLine);
  EXPECT_EQ(choice.path, testing::project_config_path());
}

TEST(ConfigDiscovery, MissingFilesAreErrorsNamingThem) {
  {
    ScopedOcioEnv env("/nonexistent/env.ocio");
    try {
      find_config();
      FAIL() << "no error";
    } catch (const ColorError& e) {
      EXPECT_THAT(e.what(), HasSubstr("/nonexistent/env.ocio"));
      EXPECT_THAT(e.what(), HasSubstr("$OCIO"));
    }
  }
  try {
    find_config(std::string("/nonexistent/given.ocio"));
    FAIL() << "no error";
  } catch (const ColorError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/given.ocio"));
    EXPECT_THAT(e.what(), HasSubstr("--ocio"));
  }
}

TEST(ConfigDiscovery, AnEmptyOcioVariableIsIgnored) {
  ScopedOcioEnv env("");
  EXPECT_EQ(find_config().source, ConfigSource::Project);
}

}  // namespace
}  // namespace rivulet::color
