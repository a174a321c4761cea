// EXR plates through OpenEXR: part/view/layer selection (ImfMultiView.h naming conventions),
// luminance/chroma through RgbaInputFile, float RGBA (and a depth channel) over the data window.
#include "rivulet/io/exr_plate_reader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <set>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticitiesAttribute.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputPart.h>
#include <OpenEXR/ImfMultiPartInputFile.h>
#include <OpenEXR/ImfMultiView.h>
#include <OpenEXR/ImfRgbaFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/exr_threads.h"

namespace rivulet::io {

namespace {

// Attributes that describe the file's layout rather than the picture; not carried.
const std::set<std::string> kStructural = {"channels",
                                           "compression",
                                           "dataWindow",
                                           "displayWindow",
                                           "lineOrder",
                                           "tiles",
                                           "type",
                                           "name",
                                           "version",
                                           "chunkCount",
                                           "view",
                                           "multiView",
                                           "dwaCompressionLevel"};

enum Component { kRed, kGreen, kBlue, kAlpha, kLuminance, kChromaRY, kChromaBY, kOther };

// OpenEXR's names: R G B A (also r g b a, red ...), and luminance/chroma Y RY BY, which stay
// upper case so that a vector's `y` is not taken for luminance.
Component component_of(const std::string& channel) {
  if (channel == "Y") return kLuminance;
  if (channel == "RY") return kChromaRY;
  if (channel == "BY") return kChromaBY;
  std::string c;
  for (char ch : channel) c += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (c == "r" || c == "red") return kRed;
  if (c == "g" || c == "green") return kGreen;
  if (c == "b" || c == "blue") return kBlue;
  if (c == "a" || c == "alpha") return kAlpha;
  return kOther;
}

// "disparityL.x" -> {"disparityL", "x"}; "R" -> {"", "R"}.
std::pair<std::string, std::string> split_layer(const std::string& base) {
  const auto dot = base.rfind('.');
  if (dot == std::string::npos) return {"", base};
  return {base.substr(0, dot), base.substr(dot + 1)};
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "'" : ", '") + (n.empty() ? "<main RGBA>" : n) + "'";
  return out.empty() ? "none" : out;
}

// A file's channels as one view sees them: base name (view removed) -> full channel name.
struct PartChannels {
  int part = 0;
  std::string part_name;
  std::map<std::string, std::string> base_to_full;
};

std::vector<std::string> file_views(const Imf::MultiPartInputFile& file) {
  std::vector<std::string> views;
  auto add = [&](const std::string& v) {
    if (!v.empty() && std::find(views.begin(), views.end(), v) == views.end()) views.push_back(v);
  };
  for (int p = 0; p < file.parts(); ++p) {
    const Imf::Header& h = file.header(p);
    if (Imf::hasMultiView(h)) {
      for (const auto& v : Imf::multiView(h)) add(v);
    } else if (h.hasView()) {
      add(h.view());
    }
  }
  return views;
}

std::string default_view(const Imf::MultiPartInputFile& file) {
  for (int p = 0; p < file.parts(); ++p) {
    const Imf::Header& h = file.header(p);
    if (Imf::hasMultiView(h)) return Imf::defaultViewName(Imf::multiView(h));
  }
  for (int p = 0; p < file.parts(); ++p) {
    if (file.header(p).hasView()) return file.header(p).view();
  }
  return "";
}

std::vector<PartChannels> channels_in_view(const Imf::MultiPartInputFile& file,
                                           const std::string& view) {
  std::vector<PartChannels> out;
  for (int p = 0; p < file.parts(); ++p) {
    const Imf::Header& h = file.header(p);
    PartChannels pc{p, h.hasName() ? h.name() : "", {}};
    if (Imf::hasMultiView(h)) {
      const auto& mv = Imf::multiView(h);
      const Imf::ChannelList in_view = Imf::channelsInView(view, h.channels(), mv);
      for (auto it = in_view.begin(); it != in_view.end(); ++it) {
        pc.base_to_full[Imf::removeViewName(it.name(), view)] = it.name();
      }
      const Imf::ChannelList shared = Imf::channelsInNoView(h.channels(), mv);
      for (auto it = shared.begin(); it != shared.end(); ++it) {
        pc.base_to_full.emplace(it.name(), it.name());
      }
    } else if (h.hasView() && h.view() != view) {
      continue;
    } else {
      for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
        pc.base_to_full[it.name()] = it.name();
      }
    }
    out.push_back(std::move(pc));
  }
  return out;
}

// Layers in one view: channel-name prefixes, and part names of parts with unprefixed channels.
std::vector<std::string> layers_of(const std::vector<PartChannels>& parts) {
  std::vector<std::string> layers;
  auto add = [&](const std::string& l) {
    if (std::find(layers.begin(), layers.end(), l) == layers.end()) layers.push_back(l);
  };
  for (const auto& pc : parts) {
    for (const auto& [base, full] : pc.base_to_full) {
      const auto [layer, channel] = split_layer(base);
      if (layer.empty() && !pc.part_name.empty() && pc.part > 0) add(pc.part_name);
      add(layer);
    }
  }
  return layers;
}

// The chosen part and the full names of the R, G, B, A, Y, RY, BY channels of the layer.
struct Choice {
  int part = -1;
  std::array<std::string, 7> full;  // indexed by Component
  bool has(Component c) const { return !full[c].empty(); }
  bool colour() const { return (has(kRed) && has(kGreen) && has(kBlue)) || has(kLuminance); }
};

Choice choose(const std::vector<PartChannels>& parts, const std::string& layer) {
  for (const auto& pc : parts) {
    Choice choice;
    choice.part = pc.part;
    const bool part_is_layer = !layer.empty() && pc.part_name == layer;
    for (const auto& [base, full] : pc.base_to_full) {
      const auto [channel_layer, channel] = split_layer(base);
      if (channel_layer == layer || (part_is_layer && channel_layer.empty())) {
        const Component c = component_of(channel);
        if (c != kOther && choice.full[c].empty()) choice.full[c] = full;
      }
    }
    if (choice.colour()) return choice;
  }
  return {};
}

void copy_header_metadata(const Imf::Header& header, Plate& plate) {
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (kStructural.count(it.name())) continue;
    plate.metadata.push_back(
        {it.name(), std::shared_ptr<const Imf::Attribute>(it.attribute().copy())});
  }
  if (Imf::hasChromaticities(header)) {
    const Imf::Chromaticities& c = Imf::chromaticities(header);
    plate.chromaticities = PlateChromaticities{c.red.x,  c.red.y,  c.green.x, c.green.y,
                                               c.blue.x, c.blue.y, c.white.x, c.white.y};
  }
  plate.pixel_aspect = header.pixelAspectRatio();
  plate.exr_compression = static_cast<int>(header.compression());
}

void read_luminance_chroma(const std::string& path, const std::string& prefix, Plate& plate) {
  Imf::RgbaInputFile in(path.c_str(), prefix, exr_thread_count());
  const Imath::Box2i dw = in.dataWindow();
  const std::size_t width = static_cast<std::size_t>(plate.data_window.width());
  std::vector<Imf::Rgba> pixels(width * static_cast<std::size_t>(plate.data_window.height()));
  in.setFrameBuffer(pixels.data() - dw.min.x -
                        static_cast<std::ptrdiff_t>(dw.min.y) * static_cast<std::ptrdiff_t>(width),
                    1, width);
  in.readPixels(dw.min.y, dw.max.y);
  for (std::size_t i = 0; i < pixels.size(); ++i) {
    plate.rgba[4 * i + 0] = pixels[i].r;
    plate.rgba[4 * i + 1] = pixels[i].g;
    plate.rgba[4 * i + 2] = pixels[i].b;
    plate.rgba[4 * i + 3] = pixels[i].a;
  }
}

// The selected depth channel of the chosen part, into plate.depth.
void read_depth_channel(Imf::MultiPartInputFile& file, const std::vector<PartChannels>& parts,
                        int part, const std::string& depth, Plate& plate) {
  const Imf::Header& h = file.header(part);
  std::string name = depth;
  for (const auto& pc : parts) {
    if (pc.part != part) continue;
    if (auto it = pc.base_to_full.find(depth); it != pc.base_to_full.end()) name = it->second;
  }
  if (!h.channels().findChannel(name)) {
    std::string names;
    for (auto it = h.channels().begin(); it != h.channels().end(); ++it) {
      names += (names.empty() ? "" : ", ") + std::string(it.name());
    }
    throw IoError(
        fmt::format("has no depth channel '{}' (--plate-depth); it has: {}", depth, names));
  }
  const Imath::Box2i dw(Imath::V2i(plate.data_window.min_x, plate.data_window.min_y),
                        Imath::V2i(plate.data_window.max_x, plate.data_window.max_y));
  const long width = plate.data_window.width();
  plate.depth.assign(static_cast<std::size_t>(width * plate.data_window.height()), 0.0f);
  Imf::FrameBuffer frame_buffer;
  frame_buffer.insert(name, Imf::Slice::Make(Imf::FLOAT, plate.depth.data(), dw, sizeof(float),
                                             sizeof(float) * static_cast<std::size_t>(width)));
  Imf::InputPart in(file, part);
  in.setFrameBuffer(frame_buffer);
  in.readPixels(dw.min.y, dw.max.y);
}

}  // namespace

PlateContents exr_plate_contents(const std::string& path) {
  Imf::MultiPartInputFile file(path.c_str(), exr_thread_count(), false);
  PlateContents contents;
  contents.views = file_views(file);
  contents.layers = layers_of(channels_in_view(file, default_view(file)));
  return contents;
}

Plate read_exr_plate(const std::string& path, const ExrFileInfo& header,
                     const PlateSelection& selection) {
  Imf::MultiPartInputFile file(path.c_str(), exr_thread_count(), false);
  const auto views = file_views(file);
  std::string view = selection.view;
  if (view.empty()) {
    view = default_view(file);
  } else if (std::find(views.begin(), views.end(), view) == views.end()) {
    throw IoError(views.empty()
                      ? fmt::format("has no views, so view '{}' cannot be read", view)
                      : fmt::format("has no view '{}'; its views: {}", view, join(views)));
  }
  const auto parts = channels_in_view(file, view);
  const Choice choice = choose(parts, selection.layer);
  if (choice.part < 0) {
    throw IoError(fmt::format("has no {} with R, G, B (or Y) channels{}; its layers{}: {}",
                              selection.layer.empty() ? std::string("main RGBA layer")
                                                      : "layer '" + selection.layer + "'",
                              view.empty() ? "" : " in view '" + view + "'",
                              view.empty() ? "" : " in that view", join(layers_of(parts))));
  }
  const ExrPartInfo& info = header.parts.at(static_cast<std::size_t>(choice.part));
  if (info.deep)
    throw IoError(fmt::format("part {} holds deep data, not a flat image", choice.part));

  Plate plate;
  plate.path = path;
  plate.view = view;
  plate.layer = selection.layer;
  plate.data_window = info.data_window;
  plate.display_window = info.display_window;
  plate.has_alpha = choice.has(kAlpha);
  plate.premultiplied = plate.has_alpha;  // OpenEXR stores associated alpha
  const Imf::Header& h = file.header(choice.part);
  copy_header_metadata(h, plate);

  const long width = plate.data_window.width();
  const std::size_t pixels = static_cast<std::size_t>(width) * plate.data_window.height();
  plate.rgba.assign(pixels * 4, 0.0f);
  for (std::size_t i = 0; i < pixels; ++i) plate.rgba[4 * i + 3] = 1.0f;

  const bool yc = !choice.has(kRed) && choice.has(kChromaRY) && choice.has(kChromaBY);
  if (yc) {
    if (file.parts() != 1) {
      throw IoError("luminance/chroma images are read from single-part files only");
    }
    const std::string& y = choice.full[kLuminance];
    read_luminance_chroma(path, y.substr(0, y.size() - 1), plate);
    plate.source_channels = {y, choice.full[kChromaRY], choice.full[kChromaBY]};
    if (plate.has_alpha) plate.source_channels.push_back(choice.full[kAlpha]);
    if (!selection.depth.empty())
      read_depth_channel(file, parts, choice.part, selection.depth, plate);
    return plate;
  }

  const Imath::Box2i dw(Imath::V2i(plate.data_window.min_x, plate.data_window.min_y),
                        Imath::V2i(plate.data_window.max_x, plate.data_window.max_y));
  const std::size_t x_stride = 4 * sizeof(float);
  const std::size_t y_stride = x_stride * static_cast<std::size_t>(width);
  Imf::FrameBuffer frame_buffer;
  const bool grey = !choice.has(kRed);
  const std::array<std::pair<Component, int>, 4> slots = {
      {{grey ? kLuminance : kRed, 0}, {kGreen, 1}, {kBlue, 2}, {kAlpha, 3}}};
  for (const auto& [component, offset] : slots) {
    const std::string& name = choice.full[component];
    if (name.empty() || (grey && (component == kGreen || component == kBlue))) continue;
    const Imf::Channel* channel = h.channels().findChannel(name);
    if (!channel || channel->xSampling != 1 || channel->ySampling != 1) {
      throw IoError(
          fmt::format("channel '{}' is subsampled ({}x{}); plates need full-resolution "
                      "channels",
                      name, channel ? channel->xSampling : 0, channel ? channel->ySampling : 0));
    }
    frame_buffer.insert(
        name, Imf::Slice::Make(Imf::FLOAT, plate.rgba.data() + offset, dw, x_stride, y_stride));
    plate.source_channels.push_back(name);
  }
  Imf::InputPart part(file, choice.part);
  part.setFrameBuffer(frame_buffer);
  part.readPixels(dw.min.y, dw.max.y);
  if (grey) {
    for (std::size_t i = 0; i < pixels; ++i) {
      plate.rgba[4 * i + 1] = plate.rgba[4 * i + 2] = plate.rgba[4 * i];
    }
  }
  if (!selection.depth.empty())
    read_depth_channel(file, parts, choice.part, selection.depth, plate);
  return plate;
}

}  // namespace rivulet::io
