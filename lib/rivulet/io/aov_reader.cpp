// AOV EXR reader (OpenEXR scanline API), the inverse of aov_writer.cpp.
#include "rivulet/io/aov_reader.h"

#include <filesystem>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/exr_threads.h"
#include "rivulet/io/plate_header.h"

namespace rivulet::io {

namespace {

constexpr long long kMaxPixels = 1LL << 28;

template <class A>
const A* attribute(const Imf::Header& h, const char* name, const std::string& path, bool required,
                   const char* expected) {
  const Imf::Attribute* a = h.findTypedAttribute<A>(name);
  if (a) return static_cast<const A*>(a);
  if (h.find(name) != h.end())
    throw IoError(fmt::format("AOV '{}': attribute {} has type {}, expected {}", path, name,
                              h[name].typeName(), expected));
  if (required)
    throw IoError(fmt::format("AOV '{}': attribute {} is missing (expected {}; not a rivulet AOV?)",
                              path, name, expected));
  return nullptr;
}

AovHeader parse_header(const Imf::Header& h, const std::string& path) {
  AovHeader out;
  const auto* pane = attribute<Imf::V2fAttribute>(h, kAttrPaneSize, path, true, "v2f metres");
  out.pane_width_m = pane->value().x;
  out.pane_height_m = pane->value().y;
  if (!(out.pane_width_m > 0) || !(out.pane_height_m > 0))
    throw IoError(fmt::format("AOV '{}': {} is {} x {}, expected positive metres", path,
                              kAttrPaneSize, out.pane_width_m, out.pane_height_m));
  const std::string side =
      attribute<Imf::StringAttribute>(h, kAttrDropsSide, path, true, "string far|near")->value();
  try {
    out.drops_side = sim::parse_drops_side(side);
  } catch (const ValueError& e) {
    throw IoError(fmt::format("AOV '{}': {}: {}", path, kAttrDropsSide, e.message()));
  }
  out.glass_thickness_m =
      attribute<Imf::FloatAttribute>(h, kAttrGlassThickness, path, true, "float metres")->value();
  if (!(out.glass_thickness_m >= 0))
    throw IoError(fmt::format("AOV '{}': {} is {}, expected >= 0 metres", path, kAttrGlassThickness,
                              out.glass_thickness_m));
  if (const auto* a = attribute<Imf::IntAttribute>(h, kAttrFrame, path, false, "int"))
    out.frame = a->value();
  if (Imf::hasFramesPerSecond(h)) {
    const Imf::Rational r = Imf::framesPerSecond(h);
    if (r.d > 0 && r.n > 0) out.fps = static_cast<double>(r.n) / r.d;
  }
  if (const auto* a = attribute<Imf::StringAttribute>(h, kAttrVersion, path, false, "string"))
    out.version = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, kAttrConfigHash, path, false, "string"))
    out.config_hash = a->value();
  if (const auto* a = attribute<Imf::StringAttribute>(h, kAttrCommandLine, path, false, "string"))
    out.command_line = a->value();
  return out;
}

void check_exists(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw IoError(fmt::format("AOV '{}': file does not exist", path));
  if (!std::filesystem::is_regular_file(path, ec))
    throw IoError(fmt::format("AOV '{}': not a regular file", path));
  // OpenEXR's C++ reader allocates what a damaged header asks for (a fuzzed string attribute of
  // 2 GB took it past any timeout); OpenEXRCore's header check (plate_header.h) weighs every
  // attribute against the file first.
  try {
    inspect_exr_header(path, PlateLimits{});
  } catch (const Error& e) {
    throw IoError(fmt::format("AOV '{}': {}", path, e.message()));
  }
}

// OpenEXR throws its own exception types (Iex::BaseExc derives from std::exception).
template <class F>
auto guarded(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw IoError(fmt::format("AOV '{}': cannot read: {}", path, e.what()));
  }
}

}  // namespace

AovHeader read_aov_header(const std::string& path) {
  check_exists(path);
  return guarded(path, [&] {
    Imf::InputFile in(path.c_str());
    return parse_header(in.header(), path);
  });
}

AovImage read_aov_exr(const std::string& path, const std::vector<field::AovChannel>& channels) {
  check_exists(path);
  return guarded(path, [&] {
    const int threads = exr_thread_count();
    Imf::InputFile in(path.c_str(), threads);
    AovImage img;
    img.header = parse_header(in.header(), path);
    const Imath::Box2i display = in.header().displayWindow();
    const long long w = static_cast<long long>(display.max.x) - display.min.x + 1;
    const long long ht = static_cast<long long>(display.max.y) - display.min.y + 1;
    if (w <= 0 || ht <= 0 || w * ht > kMaxPixels)
      throw IoError(
          fmt::format("AOV '{}': display window {}x{} is empty or too large", path, w, ht));
    img.frame.width = static_cast<int>(w);
    img.frame.height = static_cast<int>(ht);

    std::vector<field::AovChannel> wanted = channels;
    if (wanted.empty())
      for (std::size_t c = 0; c < field::kAovChannelCount; ++c)
        wanted.push_back(static_cast<field::AovChannel>(c));
    Imf::FrameBuffer fb;
    for (field::AovChannel c : wanted) {
      const char* name = field::kAovChannelNames[static_cast<std::size_t>(c)];
      if (!in.header().channels().findChannel(name))
        throw IoError(fmt::format("AOV '{}': channel {} is missing", path, name));
      std::vector<float>& plane = img.frame.plane(c);
      plane.assign(static_cast<std::size_t>(w * ht), 0.0f);
      // Base pointer for the display window's origin, without forming an out-of-range pointer
      // (Slice::Make does the offset arithmetic).
      fb.insert(name, Imf::Slice::Make(Imf::FLOAT, plane.data(), display, sizeof(float),
                                       sizeof(float) * static_cast<std::size_t>(w)));
    }
    const Imath::Box2i data = in.header().dataWindow();
    if (data.min.x < display.min.x || data.min.y < display.min.y || data.max.x > display.max.x ||
        data.max.y > display.max.y)
      throw IoError(fmt::format("AOV '{}': data window reaches outside the display window", path));
    in.setFrameBuffer(fb);
    in.readPixels(data.min.y, data.max.y);
    return img;
  });
}

}  // namespace rivulet::io
