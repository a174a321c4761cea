// libFuzzer target: the VDB reader behind `rivulet info` (io/vdb_info.h: file metadata, grid
// descriptors and, per grid, its tree).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "rivulet/core/error.h"
#include "rivulet/io/vdb_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rivulet::fuzz::write_input_file(data, size, ".vdb");
  try {
    // A file with a point grid is read in a child process: 256 MB keeps a damaged one's
    // runaway allocations short under the sanitizers.
    rivulet::io::vdb_file_info(path, std::size_t{256} << 20);
  } catch (const rivulet::Error&) {
  }
  return 0;
}
