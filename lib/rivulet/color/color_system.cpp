// ColorSystem: an OpenColorIO config, a processor cache and in-place parallel conversion of float
// images (DESIGN.md "Colour"; OCIO 2.1 CPU processors over packed image descriptions).
#include "rivulet/color/color_system.h"

#include <algorithm>
#include <functional>
#include <mutex>
#include <unordered_map>

#include <OpenColorIO/OpenColorIO.h>
#include <fmt/format.h>
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/core/error.h"

namespace OCIO = OCIO_NAMESPACE;

namespace rivulet::color {

struct ColorSystem::Impl {
  ConfigChoice choice;
  OCIO::ConstConfigRcPtr config;
  mutable std::mutex mutex;
  mutable std::unordered_map<std::string, OCIO::ConstCPUProcessorRcPtr> processors;
};

namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "'" : ", '") + n + "'";
  return out;
}

// Rows per task: enough pixels that OCIO's per-call overhead vanishes.
long rows_per_grain(long width) {
  const long rows = 16384 / std::max(width, 1L);
  return std::max(rows, 1L);
}

void apply_rows(const OCIO::ConstCPUProcessorRcPtr& cpu, float* pixels, long width, long height,
                int channels) {
  if (width <= 0 || height <= 0) return;
  if (channels < 3) {
    throw ColorError(fmt::format(
        "colour conversion needs RGB pixels (3 or more channels), got {} channel(s)", channels));
  }
  const auto ordering = channels == 4 ? OCIO::CHANNEL_ORDERING_RGBA : OCIO::CHANNEL_ORDERING_RGB;
  const ptrdiff_t x_stride = static_cast<ptrdiff_t>(channels) * sizeof(float);
  const ptrdiff_t y_stride = x_stride * width;
  tbb::parallel_for(tbb::blocked_range<long>(0, height, rows_per_grain(width)),
                    [&](const tbb::blocked_range<long>& rows) {
                      float* first = pixels + rows.begin() * width * channels;
                      OCIO::PackedImageDesc desc(first, width, rows.end() - rows.begin(), ordering,
                                                 OCIO::BIT_DEPTH_F32, sizeof(float), x_stride,
                                                 y_stride);
                      cpu->apply(desc);
                    });
}

template <class F>
auto ocio_call(const std::string& context, F&& f) {
  try {
    return f();
  } catch (const OCIO::Exception& e) {
    throw ColorError(fmt::format("{}: {}", context, e.what()));
  }
}

}  // namespace

ColorSystem ColorSystem::load(const std::optional<std::string>& ocio_path) {
  const ConfigChoice choice = find_config(ocio_path);
  return load_file(choice.path, choice.source);
}

ColorSystem ColorSystem::load_file(const std::string& path, ConfigSource source) {
  auto impl = std::make_shared<Impl>();
  impl->choice = {path, source};
  const std::string context = fmt::format("OCIO config '{}' ({})", path, impl->choice.describe());
  impl->config = ocio_call(context, [&] {
    auto config = OCIO::Config::CreateFromFile(path.c_str());
    config->validate();
    return config;
  });
  return ColorSystem(std::move(impl));
}

const ConfigChoice& ColorSystem::config() const {
  return impl_->choice;
}

bool ColorSystem::has_colorspace(const std::string& name) const {
  return !name.empty() && impl_->config->getColorSpace(name.c_str()) != nullptr;
}

void ColorSystem::require_colorspace(const std::string& name) const {
  if (has_colorspace(name)) return;
  throw ColorError(fmt::format("unknown colour space '{}' in OCIO config '{}'; valid names: {}",
                               name, impl_->choice.path, join(colorspace_names())));
}

std::string ColorSystem::canonical_name(const std::string& name) const {
  require_colorspace(name);
  return impl_->config->getColorSpace(name.c_str())->getName();
}

bool ColorSystem::is_data(const std::string& name) const {
  require_colorspace(name);
  return impl_->config->getColorSpace(name.c_str())->isData();
}

std::vector<std::string> ColorSystem::colorspace_names() const {
  const auto& config = *impl_->config;
  std::vector<std::string> names;
  const int n = config.getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL);
  for (int i = 0; i < n; ++i) {
    names.emplace_back(
        config.getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ALL, i));
  }
  return names;
}

std::vector<std::string> ColorSystem::display_names() const {
  std::vector<std::string> names;
  for (int i = 0; i < impl_->config->getNumDisplaysAll(); ++i) {
    names.emplace_back(impl_->config->getDisplayAll(i));
  }
  return names;
}

std::vector<std::string> ColorSystem::view_names(const std::string& display) const {
  const auto displays = display_names();
  if (std::find(displays.begin(), displays.end(), display) == displays.end()) {
    throw ColorError(fmt::format("unknown display '{}' in OCIO config '{}'; valid displays: {}",
                                 display, impl_->choice.path, join(displays)));
  }
  std::vector<std::string> names;
  for (int i = 0; i < impl_->config->getNumViews(display.c_str()); ++i) {
    names.emplace_back(impl_->config->getView(display.c_str(), i));
  }
  return names;
}

std::string ColorSystem::default_display() const {
  return impl_->config->getDefaultDisplay();
}

std::string ColorSystem::default_view(const std::string& display) const {
  view_names(display);
  return impl_->config->getDefaultView(display.c_str());
}

std::optional<std::string> ColorSystem::role(const std::string& role_name) const {
  const auto& config = *impl_->config;
  for (int i = 0; i < config.getNumRoles(); ++i) {
    if (role_name == config.getRoleName(i)) return std::string(config.getRoleColorSpace(i));
  }
  return std::nullopt;
}

std::string ColorSystem::scene_linear() const {
  auto space = role(OCIO::ROLE_SCENE_LINEAR);
  if (!space) {
    throw ColorError(fmt::format("OCIO config '{}' has no scene_linear role", impl_->choice.path));
  }
  return *space;
}

void ColorSystem::require_display_view(const std::string& display, const std::string& view) const {
  const auto views = view_names(display);
  if (std::find(views.begin(), views.end(), view) != views.end()) return;
  throw ColorError(
      fmt::format("unknown view '{}' of display '{}' in OCIO config '{}'; valid views: {}", view,
                  display, impl_->choice.path, join(views)));
}

namespace {

OCIO::ConstCPUProcessorRcPtr cached(const ColorSystem::Impl& impl, const std::string& key,
                                    const std::string& context,
                                    const std::function<OCIO::ConstProcessorRcPtr()>& build) {
  std::lock_guard<std::mutex> lock(impl.mutex);
  auto it = impl.processors.find(key);
  if (it != impl.processors.end()) return it->second;
  auto cpu = ocio_call(context, [&] {
    return build()->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32,
                                             OCIO::OPTIMIZATION_DEFAULT);
  });
  impl.processors.emplace(key, cpu);
  return cpu;
}

}  // namespace

void ColorSystem::convert(float* pixels, long width, long height, int channels,
                          const std::string& from, const std::string& to) const {
  require_colorspace(from);
  require_colorspace(to);
  const std::string src = canonical_name(from);
  const std::string dst = canonical_name(to);
  if (src == dst || is_data(src) || is_data(dst)) return;
  const auto cpu = cached(*impl_, "cs\x1f" + src + "\x1f" + dst,
                          fmt::format("converting '{}' to '{}'", src, dst),
                          [&] { return impl_->config->getProcessor(src.c_str(), dst.c_str()); });
  apply_rows(cpu, pixels, width, height, channels);
}

void ColorSystem::display_view(float* pixels, long width, long height, int channels,
                               const std::string& from, const std::string& display,
                               const std::string& view) const {
  require_colorspace(from);
  require_display_view(display, view);
  const std::string src = canonical_name(from);
  const auto cpu = cached(*impl_, "dv\x1f" + src + "\x1f" + display + "\x1f" + view,
                          fmt::format("display '{}' view '{}' from '{}'", display, view, src), [&] {
                            auto transform = OCIO::DisplayViewTransform::Create();
                            transform->setSrc(src.c_str());
                            transform->setDisplay(display.c_str());
                            transform->setView(view.c_str());
                            return impl_->config->getProcessor(transform);
                          });
  apply_rows(cpu, pixels, width, height, channels);
}

std::array<float, 3> ColorSystem::convert_rgb(std::array<float, 3> rgb, const std::string& from,
                                              const std::string& to) const {
  convert(rgb.data(), 1, 1, 3, from, to);
  return rgb;
}

std::array<float, 3> ColorSystem::display_view_rgb(std::array<float, 3> rgb,
                                                   const std::string& from,
                                                   const std::string& display,
                                                   const std::string& view) const {
  display_view(rgb.data(), 1, 1, 3, from, display, view);
  return rgb;
}

std::size_t ColorSystem::cached_processor_count() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->processors.size();
}

}  // namespace rivulet::color
