// libFuzzer target: the frame grammar (oiiotool frame lists, frame-sequence patterns). The first
// line is parsed as a frame list, the rest as a pattern expanded for those frames.
#include <cstddef>
#include <cstdint>
#include <string>

#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = text.find('\n');
  const std::string list = text.substr(0, newline);
  const std::string pattern = newline == std::string::npos ? "" : text.substr(newline + 1);
  try {
    const std::vector<int> frames = rivulet::core::parse_frame_list(list);
    rivulet::core::describe_frames(frames);
    const rivulet::core::FramePattern p = rivulet::core::FramePattern::parse(pattern);
    for (std::size_t i = 0; i < frames.size() && i < 64; ++i) p.expand(frames[i]);
  } catch (const rivulet::Error&) {
  }
  return 0;
}
