// OCIO config discovery: --ocio, then $OCIO, then the project config (DESIGN.md "Colour").
#include "rivulet/color/config_discovery.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::color {

namespace fs = std::filesystem;

namespace {

constexpr const char* kConfigSubpath = "ocio/config.ocio";

void require_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ColorError(
        fmt::format("OCIO config '{}' ({}) does not exist or is not a file", path, what));
  }
}

}  // namespace

std::string ConfigChoice::describe() const {
  switch (source) {
    case ConfigSource::CommandLine:
      return "--ocio";
    case ConfigSource::Environment:
      return "$OCIO";
    case ConfigSource::Project:
      break;
  }
  return "project config";
}

std::vector<std::string> project_config_candidates() {
  std::vector<std::string> candidates;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    // <prefix>/bin/rivulet -> <prefix>/share/rivulet/config/ocio/config.ocio
    candidates.push_back(
        (exe.parent_path().parent_path() / "share/rivulet/config" / kConfigSubpath).string());
  }
  candidates.push_back((fs::path(RIVULET_SOURCE_CONFIG_DIR) / kConfigSubpath).string());
  candidates.push_back((fs::path(RIVULET_INSTALL_CONFIG_DIR) / kConfigSubpath).string());
  return candidates;
}

ConfigChoice find_config(const std::optional<std::string>& explicit_path) {
  if (explicit_path && !explicit_path->empty()) {
    require_file(*explicit_path, "given with --ocio");
    return {*explicit_path, ConfigSource::CommandLine};
  }
  if (const char* env = std::getenv("OCIO"); env && *env) {
    require_file(env, "named by $OCIO");
    return {env, ConfigSource::Environment};
  }
  std::string searched;
  for (const auto& candidate : project_config_candidates()) {
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return {candidate, ConfigSource::Project};
    searched += (searched.empty() ? "" : ", ") + candidate;
  }
  throw ColorError(fmt::format(
      "no OCIO config: --ocio not given, $OCIO not set, and the project config is in none of {}",
      searched));
}

}  // namespace rivulet::color
