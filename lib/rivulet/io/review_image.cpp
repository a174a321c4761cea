// Review images: display-window cut, burn-in text (OIIO render_text with DejaVu Sans), and
// atomic PNG/JPEG/TIFF/DPX output through OIIO ImageOutput.
#include "rivulet/io/review_image.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <system_error>

#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

OIIO::ImageSpec float_spec(const RgbaImage& image) {
  return OIIO::ImageSpec(image.width, image.height, 4, OIIO::TypeFloat);
}

void add_metadata(const ReviewImageOptions& options, OIIO::ImageSpec& spec) {
  if (!options.colorspace.empty()) spec.attribute("oiio:ColorSpace", options.colorspace);
  // A JPEG comment holds at most 65533 bytes and libjpeg ends the process on a longer one: a
  // description (the command line) is cut well below that, for every format alike.
  constexpr std::size_t kMaxDescriptionBytes = 16384;
  if (!options.description.empty()) {
    std::string description = options.description;
    if (description.size() > kMaxDescriptionBytes) {
      std::size_t cut = kMaxDescriptionBytes;
      while (cut > 0 && (static_cast<unsigned char>(description[cut]) & 0xC0) == 0x80) --cut;
      description = description.substr(0, cut) + "…";
    }
    spec.attribute("ImageDescription", description);
  }
  for (const auto& a : options.metadata) {
    if (const auto* tc = dynamic_cast<const Imf::TimeCodeAttribute*>(a.value.get())) {
      const unsigned int packed[2] = {tc->value().timeAndFlags(), tc->value().userData()};
      spec.attribute("smpte:TimeCode", OIIO::TypeTimeCode, packed);
    } else if (const auto* fps = dynamic_cast<const Imf::RationalAttribute*>(a.value.get())) {
      if (a.name != "framesPerSecond") continue;
      const int rational[2] = {fps->value().n, static_cast<int>(fps->value().d)};
      spec.attribute("FramesPerSecond", OIIO::TypeRational, rational);
    }
  }
}

}  // namespace

RgbaImage display_window_image(const Plate& plate) {
  const PixelBox& dw = plate.data_window;
  const PixelBox& full = plate.display_window;
  RgbaImage image;
  image.width = static_cast<int>(full.width());
  image.height = static_cast<int>(full.height());
  image.rgba.assign(std::size_t(image.width) * image.height * 4, 0.0f);
  const int x0 = std::max(dw.min_x, full.min_x), x1 = std::min(dw.max_x, full.max_x);
  const int y0 = std::max(dw.min_y, full.min_y), y1 = std::min(dw.max_y, full.max_y);
  if (x0 > x1 || y0 > y1) return image;
  for (int y = y0; y <= y1; ++y) {
    std::copy_n(plate.pixel(x0, y), std::size_t(x1 - x0 + 1) * 4,
                image.pixel(x0 - full.min_x, y - full.min_y));
  }
  return image;
}

std::string burn_in_font() {
  for (const char* path : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                           "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"}) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) return path;
  }
  const OIIO::ROI size = OIIO::ImageBufAlgo::text_size("0", 16, "DejaVuSans");
  return size.defined() ? "DejaVuSans" : "";
}

void burn_in(RgbaImage& image, const std::vector<std::string>& lines, TextCorner corner) {
  const std::string font = burn_in_font();
  if (font.empty()) {
    throw IoError("burn-in needs a font: install Debian's fonts-dejavu-core");
  }
  OIIO::ImageBuf buf(float_spec(image), image.rgba.data());
  const int size = std::max(10, image.height / (corner == TextCorner::TopLeft ? 12 : 28));
  const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  int y = corner == TextCorner::TopLeft
              ? size * 3 / 2
              : image.height - size / 2 - int(lines.size() - 1) * (size * 5 / 4);
  for (const auto& line : lines) {
    if (!OIIO::ImageBufAlgo::render_text(
            buf, size / 2, y, line, size, font, white, OIIO::ImageBufAlgo::TextAlignX::Left,
            OIIO::ImageBufAlgo::TextAlignY::Baseline, std::max(1, size / 12))) {
      throw IoError(fmt::format("burn-in of '{}' failed: {}", line, buf.geterror()));
    }
    y += size * 5 / 4;
  }
}

void check_review_format(const std::string& path) {
  const std::string ext = extension_of(path);
  for (const char* ok : {".png", ".jpg", ".jpeg", ".tif", ".tiff", ".dpx"}) {
    if (ext == ok) return;
  }
  throw UsageError(fmt::format(
      "review output '{}': the extension '{}' is not one of .png .jpg .jpeg .tif .tiff .dpx", path,
      ext));
}

void check_review_bits(const std::string& path, int bits) {
  if (bits == 0) return;
  const std::string ext = extension_of(path);
  struct Depths {
    const char* name;
    std::vector<int> bits;
  };
  const Depths depths = ext == ".jpg" || ext == ".jpeg" ? Depths{"JPEG", {8}}
                        : ext == ".png"                 ? Depths{"PNG", {8, 16}}
                        : ext == ".dpx"                 ? Depths{"DPX", {8, 10, 16}}
                                                        : Depths{"TIFF", {8, 16}};
  if (std::find(depths.bits.begin(), depths.bits.end(), bits) != depths.bits.end()) return;
  if (depths.bits.size() == 1) {
    throw UsageError(fmt::format("--bits {}: {} '{}' holds {} bits per channel only", bits,
                                 depths.name, path, depths.bits[0]));
  }
  throw UsageError(fmt::format("--bits {}: {} '{}' holds {} bits per channel", bits, depths.name,
                               path, fmt::join(depths.bits, " or ")));
}

void write_review_image(const std::string& path, const RgbaImage& image,
                        const ReviewImageOptions& options) {
  check_review_format(path);
  check_review_bits(path, options.bits);
  const std::string ext = extension_of(path);
  const bool jpeg = ext == ".jpg" || ext == ".jpeg";
  const bool dpx = ext == ".dpx";
  int bits = options.bits;
  if (bits == 0) bits = dpx ? 10 : (ext == ".tif" || ext == ".tiff") ? 16 : 8;
  if (jpeg) bits = 8;
  const int channels = options.alpha && !jpeg ? 4 : 3;
  OIIO::ImageSpec spec(image.width, image.height, channels,
                       bits > 8 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  if (channels == 4) spec.alpha_channel = 3;
  if (dpx) spec.attribute("oiio:BitsPerSample", bits);
  if (jpeg) spec.attribute("CompressionQuality", options.jpeg_quality);
  if (ext == ".png") spec.attribute("png:compressionLevel", options.png_compression_level);
  add_metadata(options, spec);

  core::AtomicFile file(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw IoError(fmt::format("cannot write '{}': {}", path, OIIO::geterror()));
  if (!out->open(file.temp_path(), spec)) {
    throw IoError(fmt::format("cannot write '{}': {}", path, out->geterror()));
  }
  const OIIO::stride_t pixel_bytes = 4 * sizeof(float);
  if (!out->write_image(OIIO::TypeFloat, image.rgba.data(), pixel_bytes) || !out->close()) {
    throw IoError(fmt::format("cannot write '{}': {}", path, out->geterror()));
  }
  out.reset();
  file.commit();
}

RgbaImage resized(const RgbaImage& image, int width) {
  RgbaImage out;
  out.width = std::max(1, width);
  out.height = std::max(1, int(std::lround(double(image.height) * out.width / image.width)));
  out.rgba.assign(std::size_t(out.width) * out.height * 4, 0.0f);
  const OIIO::ImageBuf src(float_spec(image), const_cast<float*>(image.rgba.data()));
  OIIO::ImageBuf dst(float_spec(out), out.rgba.data());
  // A box filter as wide as the reduction (the average of the pixels each output pixel covers):
  // OIIO's default filter for shrinking is three times as wide, and 2-D, nine times the work.
  if (!OIIO::ImageBufAlgo::resize(dst, src, out.width < image.width ? "box" : "")) {
    throw IoError(fmt::format("resizing a review image failed: {}", dst.geterror()));
  }
  return out;
}

}  // namespace rivulet::io
