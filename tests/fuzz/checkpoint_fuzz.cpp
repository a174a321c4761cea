// libFuzzer target: the checkpoint reader (sim/checkpoint.h), with the hash the file claims so
// that the whole state is read.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "rivulet/core/error.h"
#include "rivulet/sim/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rivulet::fuzz::write_input_file(data, size, ".ckpt");
  try {
    rivulet::sim::read_checkpoint(path, rivulet::sim::checkpoint_config_hash(path));
  } catch (const rivulet::Error&) {
  }
  return 0;
}
