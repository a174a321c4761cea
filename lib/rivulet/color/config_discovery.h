/// @file config_discovery.h
/// @brief Which OCIO config rivulet uses (DESIGN.md "Colour"): `--ocio FILE` if given, else the
/// config named by $OCIO (the convention every OCIO tool follows), else the project config
/// (config/ocio/config.ocio installed beside the executable, in the install prefix, or in the
/// source tree for a build-tree binary).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace rivulet::color {

/// Where the chosen config came from.
enum class ConfigSource { CommandLine, Environment, Project };

/// The config to use and why.
struct ConfigChoice {
  std::string path;
  ConfigSource source = ConfigSource::Project;
  /// "--ocio", "$OCIO" or "project config", for messages.
  std::string describe() const;
};

/// The project config locations searched, in order (existing or not).
std::vector<std::string> project_config_candidates();

/// Picks the config: `explicit_path` (if non-empty), else $OCIO (if set and non-empty), else the
/// first project config candidate that exists. Throws ColorError naming the path that does not
/// exist, or listing the candidates searched when no project config is found.
ConfigChoice find_config(const std::optional<std::string>& explicit_path = std::nullopt);

}  // namespace rivulet::color
