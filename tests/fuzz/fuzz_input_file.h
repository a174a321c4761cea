/// @file fuzz_input_file.h
/// @brief For the libFuzzer targets whose reader takes a path: the fuzzer's bytes written to one
/// scratch file per process (the extension kept, so readers that pick a format from it still do).
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace rivulet::fuzz {

/// Writes `data` to /tmp/rivulet-fuzz-PID`extension` and returns that path.
inline std::string write_input_file(const std::uint8_t* data, std::size_t size,
                                    const std::string& extension) {
  const std::string path = "/tmp/rivulet-fuzz-" + std::to_string(::getpid()) + extension;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace rivulet::fuzz
