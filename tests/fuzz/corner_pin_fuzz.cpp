// libFuzzer target: the corner-pin track reader (comp/corner_pin.h) and the homography of each
// frame it reads.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.h"
#include "rivulet/comp/corner_pin.h"
#include "rivulet/core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = rivulet::fuzz::write_input_file(data, size, ".txt");
  try {
    const rivulet::comp::CornerPinTrack track = rivulet::comp::CornerPinTrack::read(path);
    for (int frame = 0; frame < 4; ++frame) {
      if (track.has(frame)) track.homography(frame, 320, 180, 180);
    }
  } catch (const rivulet::Error&) {
  }
  return 0;
}
