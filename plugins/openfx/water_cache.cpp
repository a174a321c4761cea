// Per-instance cache of the files a frame's composite reads. See water_cache.h.
#include "water_cache.h"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/comp/comp_job.h"
#include "rivulet/comp/plate_comp.h"
#include "rivulet/comp/premultiplied_color.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/io/droplets_vdb.h"
#include "rivulet/io/plate_reader.h"

namespace rivulet::ofx {
namespace {

namespace fs = std::filesystem;

// AOV frames kept: a trail history of the default length for a few frames either side.
constexpr std::size_t kMaxAovs = 48;
constexpr std::size_t kMaxMeshes = 4;

template <class Map>
void remember(Map& map, std::vector<std::string>& order, const std::string& key,
              typename Map::mapped_type value, std::size_t limit) {
  map[key] = std::move(value);
  order.erase(std::remove(order.begin(), order.end(), key), order.end());
  order.push_back(key);
  while (order.size() > limit) {
    map.erase(order.front());
    order.erase(order.begin());
  }
}

}  // namespace

std::shared_ptr<const color::ColorSystem> WaterCache::colors_locked(const std::string& ocio) {
  auto it = colors_.find(ocio);
  if (it != colors_.end()) return it->second;
  auto colors = std::make_shared<const color::ColorSystem>(
      color::ColorSystem::load(ocio.empty() ? std::nullopt : std::optional<std::string>(ocio)));
  colors_[ocio] = colors;
  return colors;
}

std::shared_ptr<const io::AovImage> WaterCache::aov_locked(const std::string& path) {
  std::error_code ec;
  const auto written = fs::last_write_time(path, ec);
  auto it = aovs_.find(path);
  if (it != aovs_.end() && !ec && it->second.written == written) return it->second.image;
  // Every AOV is read with the current frame's channels (wetness too), so one cached frame
  // serves as a current frame and as trail history alike.
  auto image = std::make_shared<const io::AovImage>(comp::read_shading_aovs(path, true));
  remember(aovs_, aov_order_, path, CachedAov{written, image}, kMaxAovs);
  return image;
}

std::vector<int> WaterCache::history_locked(const EffectParams& params, int frame) {
  if (params.aov.empty()) throw UsageError("AOV files: no AOV sequence is given");
  const auto pattern = core::FramePattern::parse(params.aov);
  const std::vector<int> needed = comp::trail_history(frame, params.settings.trails, frames_);
  const bool all_known =
      pattern_ == params.aov && std::all_of(needed.begin(), needed.end(), [&](int f) {
        return std::binary_search(frames_.begin(), frames_.end(), f);
      });
  if (!all_known) {  // a new pattern, or files written since: look again
    frames_ = pattern.frames_on_disk();
    pattern_ = params.aov;
  }
  const std::vector<int> history = comp::trail_history(frame, params.settings.trails, frames_);
  for (int f : history) {
    if (std::binary_search(frames_.begin(), frames_.end(), f)) continue;
    const std::string why = f == frame ? "" : fmt::format(" (for the trails of frame {})", frame);
    throw FrameError(
        fmt::format("AOV frame {}{} is missing: '{}' does not exist (the AOVs '{}' "
                    "have frames {})",
                    f, why, pattern.expand(f), params.aov, core::describe_frames(frames_)));
  }
  return history;
}

FrameInputs WaterCache::inputs(const EffectParams& params, int frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  FrameInputs in;
  in.colors = colors_locked(params.ocio);
  const auto pattern = core::FramePattern::parse(params.aov);
  for (int f : history_locked(params, frame)) in.history.push_back(aov_locked(pattern.expand(f)));
  in.aov_path = pattern.expand(frame);
  if (params.settings.mode == comp::CompMode::Raytrace) {
    if (params.vdb.empty()) throw UsageError("raytrace mode needs the VDB files (the droplets)");
    const std::string vdb = core::FramePattern::parse(params.vdb).expand(frame);
    auto it = meshes_.find(vdb);
    if (it != meshes_.end()) {
      in.mesh = it->second;
    } else {
      if (!fs::exists(vdb)) {
        throw FrameError(fmt::format("VDB frame {} is missing: '{}' does not exist", frame, vdb));
      }
      in.mesh = comp::droplet_mesh_for(*io::read_droplets_grid(vdb), in.history.back()->header);
      remember(meshes_, mesh_order_, vdb, in.mesh, kMaxMeshes);
    }
  }
  if (!params.env.empty()) {
    const auto key = std::make_tuple(params.ocio, params.env, params.env_colorspace);
    auto it = environments_.find(key);
    if (it != environments_.end()) {
      in.environment = it->second;
    } else {
      if (!fs::exists(params.env)) {
        throw IoError(fmt::format("Environment '{}' does not exist", params.env));
      }
      const std::string working = in.colors->scene_linear();
      const std::string space = params.env_colorspace.empty() ? working : params.env_colorspace;
      in.colors->require_colorspace(space);
      io::Plate env = io::read_plate(params.env);
      comp::convert_premultiplied(env, false, *in.colors, space,
                                  comp::ColorTarget{working, "", ""});
      in.environment = std::make_shared<const comp::EnvironmentMap>(env);
      environments_[key] = in.environment;
    }
  }
  return in;
}

void WaterCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  colors_.clear();
  pattern_.clear();
  frames_.clear();
  aovs_.clear();
  aov_order_.clear();
  meshes_.clear();
  mesh_order_.clear();
  environments_.clear();
}

}  // namespace rivulet::ofx
