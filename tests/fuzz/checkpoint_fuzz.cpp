// libFuzzer target: the checkpoint reader (sim/checkpoint.h). The fuzzer's bytes are the body of
// a checkpoint: its FNV-1a 64 checksum is appended (as write_checkpoint does) so that mutations
// reach the parser behind the checksum, and it is read with the hash it claims. Seeds are
// checkpoints with their last 8 bytes (the checksum) cut off (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_input_file.h"
#include "rivulet/core/error.h"
#include "rivulet/sim/checkpoint.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::uint8_t> file(data, data + size);
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a 64, the checkpoint's checksum
  for (std::uint8_t c : file) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  for (int b = 0; b < 8; ++b) file.push_back(static_cast<std::uint8_t>(hash >> (8 * b)));
  const std::string path = rivulet::fuzz::write_input_file(file.data(), file.size(), ".ckpt");
  try {
    rivulet::sim::read_checkpoint(path, rivulet::sim::checkpoint_config_hash(path));
  } catch (const rivulet::Error&) {
  }
  return 0;
}
