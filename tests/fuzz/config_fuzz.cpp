// libFuzzer target: the config loader (YAML parse, schema resolution of `rivulet sim`'s keys,
// the cross-key checks and the printed-back YAML). Every bad input must end in a rivulet Error.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/sim/sim_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rivulet::core::Config config = rivulet::core::Config::load_string(text, "fuzz.yaml", {});
    const rivulet::core::ResolvedConfig resolved = rivulet::sim::sim_schema().resolve(config);
    rivulet::sim::params_from_config(resolved, &config);
    resolved.to_yaml();
  } catch (const rivulet::Error&) {
  }
  return 0;
}
