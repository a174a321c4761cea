// The comp's layer names. See layer_names.h.
#include "rivulet/comp/layer_names.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rivulet/core/error.h"

namespace rivulet::comp {

const std::vector<std::string>& layer_names() {
  static const std::vector<std::string> names = {"drops", "trails", "stmap", "motion",
                                                 "cryptomatte"};
  return names;
}

LayerSet parse_layer_names(const std::vector<std::string>& names, const std::string& option) {
  LayerSet layers;
  bool* const flags[] = {&layers.drops, &layers.trails, &layers.stmap, &layers.motion,
                         &layers.cryptomatte};
  const auto& valid = layer_names();
  for (const std::string& name : names) {
    if (name.empty()) continue;
    std::size_t i = 0;
    while (i < valid.size() && valid[i] != name) ++i;
    if (i == valid.size()) {
      throw UsageError(
          fmt::format("{}: unknown layer '{}' (valid: {})", option, name, fmt::join(valid, ", ")));
    }
    *flags[i] = true;
  }
  return layers;
}

}  // namespace rivulet::comp
