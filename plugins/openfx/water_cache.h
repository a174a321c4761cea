/// @file water_cache.h
/// @brief What one effect instance reads from disk, kept between renders behind one lock, so
/// scrubbing and proxy renders do not read a file twice and two render threads may share it
/// (OpenFX "Thread Safety": the effect is FullySafe): the AOV frames (a frame's water is
/// blended from it and its trail history), the droplet meshes of the VDBs (raytrace), the OCIO
/// config and the environment map. Reading happens under the lock; shading does not.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "effect_params.h"
#include "rivulet/color/color_system.h"
#include "rivulet/comp/environment_map.h"
#include "rivulet/comp/optics/droplet_mesh.h"
#include "rivulet/io/aov_reader.h"

namespace rivulet::ofx {

/// Everything one frame's composite needs from disk.
struct FrameInputs {
  std::shared_ptr<const color::ColorSystem> colors;
  std::vector<std::shared_ptr<const io::AovImage>> history;  ///< oldest first, the frame last
  std::string aov_path;                                      ///< the frame's AOV file
  std::shared_ptr<comp::DropletMesh> mesh;                   ///< raytrace only
  std::shared_ptr<const comp::EnvironmentMap> environment;   ///< when a file is given
};

class WaterCache {
 public:
  /// The inputs of AOV frame `frame` for `params`, read or taken from the cache. Throws the
  /// error a user should see (a missing AOV or VDB frame, a damaged file, a bad colour space).
  FrameInputs inputs(const EffectParams& params, int frame);
  /// Forgets everything (the host's purge-caches action).
  void clear();

 private:
  std::shared_ptr<const color::ColorSystem> colors_locked(const std::string& ocio);
  std::shared_ptr<const io::AovImage> aov_locked(const std::string& path);
  std::vector<int> history_locked(const EffectParams& params, int frame);

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const color::ColorSystem>> colors_;
  std::string pattern_;      ///< the AOV pattern frames_ belongs to
  std::vector<int> frames_;  ///< its frames on disk
  struct CachedAov {
    std::filesystem::file_time_type written;  ///< a file written again is read again
    std::shared_ptr<const io::AovImage> image;
  };
  std::map<std::string, CachedAov> aovs_;                             ///< by path
  std::vector<std::string> aov_order_;                                ///< oldest read first
  std::map<std::string, std::shared_ptr<comp::DropletMesh>> meshes_;  ///< by VDB path
  std::vector<std::string> mesh_order_;
  std::map<std::tuple<std::string, std::string, std::string>,
           std::shared_ptr<const comp::EnvironmentMap>>
      environments_;  ///< by (config, file, colour space)
};

}  // namespace rivulet::ofx
