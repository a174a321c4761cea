/// @file loaded_config.h
/// @brief What rivulet.Config holds: the config as loaded (with its sources, for messages and
/// map paths), the resolved config, its SimParams and hash, as `rivulet sim` derives them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rivulet/core/config.h"
#include "rivulet/sim/params.h"
#include "rivulet/sim/simulation.h"

namespace rivulet::python {

struct LoadedConfig {
  std::string path;  ///< the file it was loaded from ("" for a string)
  std::vector<std::string> sets;
  core::Config source;
  core::ResolvedConfig resolved;
  sim::SimParams params;
  std::string hash;

  /// Loads `path` (or, when `from_string`, parses it as YAML text named `name`), applies the
  /// `sets` overrides in order and resolves it against the simulation's schema.
  static std::shared_ptr<LoadedConfig> load(const std::string& path_or_text,
                                            const std::vector<std::string>& sets, bool from_string,
                                            const std::string& name);
  /// The affinity map, emit mask and flow map the config names, loaded as `rivulet sim` loads
  /// them (a relative path is relative to the config file's folder).
  sim::SimMaps load_maps() const;
};

}  // namespace rivulet::python
