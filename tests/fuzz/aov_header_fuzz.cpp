// libFuzzer target: the AOV EXR readers (io/aov_reader.h header, then the channels) and the
// `info` EXR summary (io/exr_info.h).
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "rivulet/core/error.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/exr_info.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rivulet::fuzz::write_input_file(data, size, ".exr");
  try {
    rivulet::io::exr_file_info(path);
  } catch (const rivulet::Error&) {
  }
  try {
    rivulet::io::read_aov_header(path);
    rivulet::io::read_aov_exr(path);
  } catch (const rivulet::Error&) {
  }
  return 0;
}
