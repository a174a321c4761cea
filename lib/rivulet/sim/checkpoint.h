/// @file checkpoint.h
/// @brief Checkpoints: the whole SimState after a frame, in a portable binary file
/// (little-endian, doubles as their exact IEEE-754 bits, a checksum at the end) that carries
/// the hash of the config it was made with. A resume with another config is refused.
#pragma once

#include <string>

#include "rivulet/sim/simulation.h"

namespace rivulet::sim {

/// Writes `state` to `path` atomically.
void write_checkpoint(const std::string& path, const SimState& state,
                      const std::string& config_hash);

/// Reads a checkpoint; throws IoError naming the file when it is missing, damaged or
/// truncated, and ValueError naming both hashes when it was made with another config.
SimState read_checkpoint(const std::string& path, const std::string& expected_config_hash);

/// The config hash stored in a checkpoint (IoError if unreadable).
std::string checkpoint_config_hash(const std::string& path);

}  // namespace rivulet::sim
