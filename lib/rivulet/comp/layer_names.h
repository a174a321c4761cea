/// @file layer_names.h
/// @brief The names of the comp's optional output layers (docs/comp.md "Output"), as
/// `rivulet comp --layers` and the Python module's `rivulet.comp(layers=...)` take them, read in
/// one place so that both offer the same layers.
#pragma once

#include <string>
#include <vector>

#include "rivulet/comp/compositor.h"

namespace rivulet::comp {

/// The layer names, in the order the docs list them.
const std::vector<std::string>& layer_names();

/// The layers `names` asks for (empty names are skipped). Throws UsageError naming `option`,
/// the unknown name and the valid ones.
LayerSet parse_layer_names(const std::vector<std::string>& names, const std::string& option);

}  // namespace rivulet::comp
