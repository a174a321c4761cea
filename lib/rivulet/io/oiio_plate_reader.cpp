// Non-EXR plates through OIIO ImageInput (DESIGN.md "Errors and bad input": not through
// ImageCache-backed ImageBufs, which abort on some damaged files), with the spec validated before
// the pixel buffer exists.
#include "rivulet/io/oiio_plate_reader.h"

#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {

std::string oiio_error(const OIIO::ImageInput* in) {
  std::string message = in ? in->geterror() : OIIO::geterror();
  if (message.empty()) message = "unknown OpenImageIO error";
  for (char& c : message) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return message;
}

void carry_metadata(const OIIO::ImageSpec& spec, Plate& plate) {
  for (const auto& p : spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("oiio:", 0) == 0) continue;
    std::shared_ptr<const Imf::Attribute> value;
    const OIIO::TypeDesc type = p.type();
    std::string out_name = name;
    if (name == "smpte:TimeCode" && type == OIIO::TypeTimeCode) {
      const auto* v = static_cast<const unsigned int*>(p.data());
      value = std::make_shared<Imf::TimeCodeAttribute>(Imf::TimeCode(v[0], v[1]));
      out_name = "timeCode";
    } else if (name == "FramesPerSecond" && type == OIIO::TypeRational) {
      const auto* v = static_cast<const int*>(p.data());
      value = std::make_shared<Imf::RationalAttribute>(
          Imf::Rational(v[0], static_cast<unsigned int>(std::max(v[1], 1))));
      out_name = "framesPerSecond";
    } else if (name == "dpx:FrameRate" && type == OIIO::TypeFloat && p.get_float() > 0) {
      value = std::make_shared<Imf::RationalAttribute>(Imf::Rational(double(p.get_float())));
      out_name = "framesPerSecond";
    } else if (type == OIIO::TypeString) {
      value = std::make_shared<Imf::StringAttribute>(p.get_string());
    } else if (type == OIIO::TypeFloat) {
      value = std::make_shared<Imf::FloatAttribute>(p.get_float());
    } else if (type == OIIO::TypeInt) {
      value = std::make_shared<Imf::IntAttribute>(p.get_int());
    }
    if (value) plate.metadata.push_back({out_name, value});
  }
}

}  // namespace

Plate read_oiio_plate(const std::string& path, const PlateLimits& limits) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw IoError(fmt::format("cannot be read as an image: {}", oiio_error(nullptr)));
  const OIIO::ImageSpec& spec = in->spec();
  if (spec.depth > 1) throw IoError("is a volume image, not a plate");
  if (spec.deep) throw IoError("holds deep data, not a flat image");
  if (spec.nchannels < 1 || spec.nchannels > limits.max_channels) {
    throw IoError(
        fmt::format("has {} channels (1 to {} accepted)", spec.nchannels, limits.max_channels));
  }
  Plate plate;
  plate.path = path;
  plate.data_window = {spec.x, spec.y, spec.x + spec.width - 1, spec.y + spec.height - 1};
  plate.display_window = {spec.full_x, spec.full_y, spec.full_x + spec.full_width - 1,
                          spec.full_y + spec.full_height - 1};
  validate_windows(plate.data_window, plate.display_window, limits);

  const int n = spec.nchannels;
  const std::size_t pixels =
      static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  std::vector<float> buffer(pixels * static_cast<std::size_t>(n));
  if (!in->read_image(0, 0, 0, n, OIIO::TypeFloat, buffer.data())) {
    throw IoError(fmt::format("pixels do not decode: {}", oiio_error(in.get())));
  }
  const int alpha = spec.alpha_channel >= 0 ? spec.alpha_channel : (n == 2 || n == 4 ? n - 1 : -1);
  const bool grey = n < 3;
  plate.has_alpha = alpha >= 0;
  // OIIO hands alpha images over associated unless told otherwise (oiio:UnassociatedAlpha).
  plate.premultiplied = plate.has_alpha;
  plate.pixel_aspect = spec.get_float_attribute("PixelAspectRatio", 1.0f);
  plate.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    const float* src = &buffer[i * static_cast<std::size_t>(n)];
    float* dst = &plate.rgba[i * 4];
    dst[0] = src[0];
    dst[1] = grey ? src[0] : src[1];
    dst[2] = grey ? src[0] : src[2];
    dst[3] = alpha >= 0 ? src[alpha] : 1.0f;
  }
  for (int c = 0; c < n; ++c) plate.source_channels.push_back(spec.channel_name(c));
  carry_metadata(spec, plate);
  in->close();
  return plate;
}

}  // namespace rivulet::io
