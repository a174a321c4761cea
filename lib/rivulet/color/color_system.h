/// @file color_system.h
/// @brief rivulet's colour management through OpenColorIO (DESIGN.md "Colour"): one loaded
/// config, colour-space and display/view conversions of float images in place, in parallel.
///
/// Processors are built once per (from, to) or (from, display, view) and reused from every
/// thread. Names may be colour-space names, aliases or roles. An unknown name is a ColorError
/// that lists the valid names. Data colour spaces (`isdata`, e.g. `Raw`) are never converted:
/// a conversion from or to one leaves the pixels as they are. Only the first three channels
/// (RGB) of an image are converted; alpha and any further channels are left untouched.
///
///   auto colors = color::ColorSystem::load();             // --ocio, $OCIO or project config
///   colors.convert(rgba.data(), width, height, 4, "ARRI LogC3 (EI800)", "ACEScg");
///   colors.display_view(rgba.data(), width, height, 4, "ACEScg", "sRGB - Display",
///                       "ACES 1.0 - SDR Video");
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rivulet/color/config_discovery.h"

namespace rivulet::color {

/// A loaded OCIO config with a processor cache. Cheap to copy (copies share the config and the
/// cache); all const members are safe to call from several threads.
class ColorSystem {
 public:
  /// Loads the config find_config(ocio_path) picks. Throws ColorError naming the file when it
  /// does not load or does not validate.
  static ColorSystem load(const std::optional<std::string>& ocio_path = std::nullopt);
  /// Loads a config file directly (no discovery).
  static ColorSystem load_file(const std::string& path,
                               ConfigSource source = ConfigSource::CommandLine);

  const ConfigChoice& config() const;

  /// True when `name` is a colour space, alias or role of the config.
  bool has_colorspace(const std::string& name) const;
  /// The colour-space name an alias or role stands for. Throws ColorError listing the valid
  /// names when it is unknown.
  std::string canonical_name(const std::string& name) const;
  /// True for data spaces (`isdata: true`), which are never converted.
  bool is_data(const std::string& name) const;
  /// Colour-space names (all, active and inactive), in config order.
  std::vector<std::string> colorspace_names() const;
  /// Display names, and the views of one display (ColorError for an unknown display).
  std::vector<std::string> display_names() const;
  std::vector<std::string> view_names(const std::string& display) const;
  std::string default_display() const;
  std::string default_view(const std::string& display) const;
  /// The colour space a role names, if the config has the role (e.g. "scene_linear").
  std::optional<std::string> role(const std::string& role_name) const;
  /// The working space: the `scene_linear` role.
  std::string scene_linear() const;

  /// Throws ColorError (listing the valid names) unless `name` is a colour space.
  void require_colorspace(const std::string& name) const;
  /// Throws ColorError (listing the valid names) unless `display` and its `view` exist.
  void require_display_view(const std::string& display, const std::string& view) const;

  /// Converts `width`×`height` interleaved float pixels of `channels` (≥ 3) channels in place,
  /// rows in parallel.
  void convert(float* pixels, long width, long height, int channels, const std::string& from,
               const std::string& to) const;
  /// Applies the display/view transform from `from` to `display`/`view` in place.
  void display_view(float* pixels, long width, long height, int channels, const std::string& from,
                    const std::string& display, const std::string& view) const;
  /// One RGB value through convert() (for tests, pickers and messages).
  std::array<float, 3> convert_rgb(std::array<float, 3> rgb, const std::string& from,
                                   const std::string& to) const;
  std::array<float, 3> display_view_rgb(std::array<float, 3> rgb, const std::string& from,
                                        const std::string& display, const std::string& view) const;

  /// Number of distinct CPU processors built so far (each is built once).
  std::size_t cached_processor_count() const;

  struct Impl;

 private:
  explicit ColorSystem(std::shared_ptr<Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<Impl> impl_;
};

}  // namespace rivulet::color
