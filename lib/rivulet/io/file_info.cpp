// `rivulet info` dispatch by magic number, and the text form of a report.
#include "rivulet/io/file_info.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "rivulet/core/config.h"
#include "rivulet/core/error.h"
#include "rivulet/io/exr_core.h"
#include "rivulet/io/exr_info.h"
#include "rivulet/io/vdb_info.h"
#include "rivulet/sim/sim_config.h"

namespace rivulet::io {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

bool has_yaml_extension(const std::string& path) {
  const std::string ext = fs::path(path).extension().string();
  return ext == ".yaml" || ext == ".yml";
}

/// The config resolved against the simulation's schema (defaults filled in, cross-key checks
/// run), as canonical YAML with its hash: what `rivulet sim --config` would run.
nlohmann::json config_file_info(const std::string& path) {
  const core::Config config = core::Config::load_file(path);
  const core::ResolvedConfig resolved = sim::sim_schema().resolve(config);
  sim::params_from_config(resolved, &config);
  return {{"path", path},
          {"format", "rivulet config"},
          {"hash", resolved.hash()},
          {"yaml", resolved.to_yaml()}};
}

std::string compact(const json& value) {
  return value.is_string() ? value.get<std::string>()
                           : value.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string window_text(const json& w) {
  return fmt::format("({}, {}) - ({}, {})  {} x {}", w["min"][0].dump(), w["min"][1].dump(),
                     w["max"][0].dump(), w["max"][1].dump(), w["width"].dump(), w["height"].dump());
}

void append_metadata(std::string& out, const json& meta, const char* indent) {
  for (const auto& [key, value] : meta.items()) {
    out += fmt::format("{}{:<24} {}\n", indent, key, compact(value));
  }
}

std::string exr_text(const json& info) {
  std::string out = fmt::format("{}: OpenEXR, {} part{}\n", info["path"].get<std::string>(),
                                info["parts"].size(), info["parts"].size() == 1 ? "" : "s");
  int index = 0;
  for (const json& part : info["parts"]) {
    out += fmt::format("  part {}{}: {}, compression {}\n", index++,
                       part.contains("name") ? " '" + part["name"].get<std::string>() + "'" : "",
                       part["storage"].get<std::string>(), part["compression"].get<std::string>());
    out += fmt::format("    data window     {}\n", window_text(part["dataWindow"]));
    out += fmt::format("    display window  {}\n", window_text(part["displayWindow"]));
    out += fmt::format("    channels ({}):\n", part["channels"].size());
    for (const json& c : part["channels"]) {
      const int xs = c["xSampling"].get<int>(), ys = c["ySampling"].get<int>();
      out += fmt::format("      {:<20} {}{}\n", c["name"].get<std::string>(),
                         c["type"].get<std::string>(),
                         xs == 1 && ys == 1 ? "" : fmt::format(", sampling {} {}", xs, ys));
    }
    out += "    attributes:\n";
    for (const auto& [name, a] : part["attributes"].items()) {
      if (name == "channels") continue;
      const std::string type = a["type"].get<std::string>();
      out += fmt::format("      {:<24} {:<14} {}\n", name, type,
                         type == "box2i" ? window_text(a["value"]) : compact(a["value"]));
    }
  }
  return out;
}

std::string vdb_text(const json& info) {
  std::string out = fmt::format("{}: OpenVDB (file format {}), {} grid{}\n",
                                info["path"].get<std::string>(), compact(info["libraryVersion"]),
                                info["grids"].size(), info["grids"].size() == 1 ? "" : "s");
  if (!info["metadata"].empty()) {
    out += "  file metadata:\n";
    append_metadata(out, info["metadata"], "    ");
  }
  for (const json& g : info["grids"]) {
    const json& vs = g["voxelSize"];
    out += fmt::format("  grid '{}': {}, class {}, voxel size {} x {} x {}\n",
                       g["name"].get<std::string>(), g["valueType"].get<std::string>(),
                       g["class"].get<std::string>(), vs[0].dump(), vs[1].dump(), vs[2].dump());
    out += fmt::format("    active voxels   {}\n", g["activeVoxels"].dump());
    if (!g["indexBBox"].is_null()) {
      out += fmt::format("    index bbox      {} - {}\n", g["indexBBox"]["min"].dump(),
                         g["indexBBox"]["max"].dump());
      out += fmt::format("    world bbox      {} - {}\n", g["worldBBox"]["min"].dump(),
                         g["worldBBox"]["max"].dump());
    }
    if (g.contains("points")) {
      out += fmt::format("    points          {}\n", g["points"].dump());
      std::string names;
      for (const json& a : g["attributes"]) {
        names += fmt::format("{}{} ({})", names.empty() ? "" : ", ", a["name"].get<std::string>(),
                             a["type"].get<std::string>());
      }
      out += fmt::format("    attributes      {}\n", names);
    }
    out += "    metadata:\n";
    append_metadata(out, g["metadata"], "      ");
  }
  return out;
}

std::string config_text(const json& info) {
  return fmt::format("{}: rivulet config, hash {}\n{}", info["path"].get<std::string>(),
                     info["hash"].get<std::string>(), info["yaml"].get<std::string>());
}

}  // namespace

FileKind sniff_file_kind(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) {
    throw IoError(fmt::format("'{}' does not exist", path));
  }
  if (fs::is_directory(status)) {
    throw IoError(fmt::format("'{}' is a folder, not an image, volume or config", path));
  }
  // A FIFO or device would block or never end: only regular files are read.
  if (!fs::is_regular_file(status)) {
    throw IoError(fmt::format("'{}' is not a regular file (a pipe, socket or device)", path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(fmt::format("cannot open '{}' for reading", path));
  std::array<unsigned char, 8> magic{};
  in.read(reinterpret_cast<char*>(magic.data()), magic.size());
  const std::streamsize got = in.gcount();
  if (is_exr_magic(magic.data(), static_cast<std::size_t>(got))) {
    return FileKind::Exr;
  }
  // OpenVDB's magic is the int64 0x56444220 ("VDB ") written little-endian.
  static constexpr std::array<unsigned char, 8> vdb_magic = {0x20, 0x42, 0x44, 0x56, 0, 0, 0, 0};
  if (got == 8 && magic == vdb_magic) return FileKind::Vdb;
  if (has_yaml_extension(path)) return FileKind::Config;
  return FileKind::Unknown;
}

nlohmann::json file_info(const std::string& path) {
  switch (sniff_file_kind(path)) {
    case FileKind::Exr:
      return exr_file_info(path);
    case FileKind::Vdb:
      return vdb_file_info(path);
    case FileKind::Config:
      return config_file_info(path);
    case FileKind::Unknown:
      break;
  }
  throw IoError(fmt::format(
      "'{}' is not an OpenEXR image, an OpenVDB volume or a YAML config (.yaml/.yml)", path));
}

std::string format_file_info(const nlohmann::json& info) {
  const std::string format = info.value("format", "");
  if (format == "OpenEXR") return exr_text(info);
  if (format == "OpenVDB") return vdb_text(info);
  return config_text(info);
}

}  // namespace rivulet::io
