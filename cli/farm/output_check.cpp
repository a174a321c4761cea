// Checks of the files a farm task leaves (see output_check.h), with the project's own readers
// (io::read_aov_exr, io::read_vdb_grid, sim::read_checkpoint) and OpenImageIO for images.
#include "cli/farm/output_check.h"

#include <filesystem>
#include <fstream>

#include <OpenImageIO/imagebuf.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/aov_reader.h"
#include "rivulet/io/vdb_reader.h"
#include "rivulet/sim/checkpoint.h"

namespace rivulet::cli::farm {
namespace {

namespace fs = std::filesystem;

void check_image(const std::string& path) {
  OIIO::ImageBuf image(path);
  if (!image.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    throw IoError(fmt::format("{}: cannot be read: {}", path, image.geterror()));
  }
  const std::vector<std::string>& names = image.spec().channelnames;
  for (const char* c : {"R", "G", "B"}) {
    if (std::find(names.begin(), names.end(), c) == names.end()) {
      throw IoError(fmt::format("{}: no {} channel", path, c));
    }
  }
}

void check_movie(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[8] = {};
  in.read(head, sizeof head);
  if (!in || std::string(head + 4, 4) != "ftyp") {
    throw IoError(fmt::format("{}: not an MP4 (no ftyp box)", path));
  }
}

void check(const TaskOutput& o, const std::string& config_hash) {
  if (!fs::is_regular_file(o.path)) throw IoError(fmt::format("{}: missing", o.path));
  if (o.kind == "checkpoint") {
    const sim::SimState state = sim::read_checkpoint(o.path, config_hash);
    if (state.frame != o.frame) {
      throw IoError(
          fmt::format("{}: a checkpoint of frame {}, expected {}", o.path, state.frame, o.frame));
    }
  } else if (o.kind == "aov") {
    const io::AovImage aov = io::read_aov_exr(o.path);
    if (aov.header.frame != o.frame) {
      throw IoError(
          fmt::format("{}: rivulet/frame is {}, expected {}", o.path, aov.header.frame, o.frame));
    }
    if (aov.header.config_hash != config_hash) {
      throw IoError(fmt::format("{}: rivulet/configHash is {}, the shot's sim config has {}",
                                o.path, aov.header.config_hash, config_hash));
    }
  } else if (o.kind == "vdb") {
    io::read_vdb_grid(o.path, "droplets");
  } else if (o.kind == "image") {
    check_image(o.path);
  } else if (o.kind == "movie") {
    check_movie(o.path);
  } else {
    throw IoError(fmt::format("{}: unknown output kind '{}' in the manifest", o.path, o.kind));
  }
}

}  // namespace

std::string output_problem(const TaskOutput& output, const std::string& config_hash) {
  try {
    check(output, config_hash);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

bool task_outputs_valid(const Task& task, const std::string& config_hash) {
  for (const TaskOutput& o : task.outputs) {
    if (!output_problem(o, config_hash).empty()) return false;
  }
  return true;
}

}  // namespace rivulet::cli::farm
