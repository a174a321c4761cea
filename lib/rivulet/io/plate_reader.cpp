// One plate file, any format: dispatch by magic number, header validation, decode, non-finite
// replacement, and every library failure turned into a one-line IoError naming the file.
#include "rivulet/io/plate_reader.h"

#include <cmath>
#include <filesystem>
#include <new>
#include <system_error>

#include <OpenImageIO/imageio.h>
#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/io/exr_core.h"
#include "rivulet/io/oiio_plate_reader.h"

namespace rivulet::io {

namespace {

std::string one_line(std::string message) {
  for (char& c : message) {
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  }
  return printable(message);
}

// Runs f; whatever escapes becomes IoError "plate 'path': ...".
template <class F>
auto guarded(const std::string& path, F&& f) {
  const std::string context = fmt::format("plate '{}'", path);
  try {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw IoError("does not exist");
    if (!std::filesystem::is_regular_file(path, ec)) throw IoError("is not a file");
    return f();
  } catch (Error& e) {
    IoError error(one_line(e.message()));
    error.add_context(context);
    throw error;
  } catch (const std::bad_alloc&) {
    throw IoError(context + ": out of memory while decoding (damaged file?)");
  } catch (const std::exception& e) {
    throw IoError(fmt::format("{}: damaged or unreadable: {}", context, one_line(e.what())));
  } catch (...) {
    throw IoError(context + ": damaged or unreadable (unknown error while decoding)");
  }
}

}  // namespace

long replace_nonfinite(std::vector<float>& values) {
  long replaced = 0;
  for (float& v : values) {
    if (std::isfinite(v)) continue;
    v = std::isnan(v) ? 0.0f : (v > 0 ? 65504.0f : -65504.0f);
    ++replaced;
  }
  return replaced;
}

Plate read_plate(const std::string& path, const PlateReadOptions& options) {
  return guarded(path, [&] {
    Plate plate;
    if (is_exr_file(path)) {
      const ExrFileInfo header = inspect_exr_header(path, options.limits);
      plate = read_exr_plate(path, header, options.selection);
    } else {
      if (!options.selection.layer.empty() || !options.selection.view.empty()) {
        throw IoError("is not an OpenEXR file, so it has no layers or views to select");
      }
      if (!options.selection.depth.empty()) {
        throw IoError(
            fmt::format("is not an OpenEXR file, so it has no depth channel '{}' (--plate-depth)",
                        options.selection.depth));
      }
      plate = read_oiio_plate(path, options.limits);
    }
    plate.nonfinite_replaced = replace_nonfinite(plate.rgba);
    return plate;
  });
}

PlateHeaderSummary read_plate_header(const std::string& path, const PlateLimits& limits) {
  return guarded(path, [&] {
    PlateHeaderSummary summary;
    if (is_exr_file(path)) {
      const ExrFileInfo header = inspect_exr_header(path, limits);
      summary.format = "openexr";
      summary.data_window = header.parts.front().data_window;
      summary.display_window = header.parts.front().display_window;
      for (const auto& c : header.parts.front().channels) summary.channels.push_back(c.name);
      summary.contents = exr_plate_contents(path);
      return summary;
    }
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw IoError(fmt::format("cannot be read as an image: {}", OIIO::geterror()));
    const OIIO::ImageSpec& spec = in->spec();
    summary.format = in->format_name();
    summary.data_window = {spec.x, spec.y, spec.x + spec.width - 1, spec.y + spec.height - 1};
    summary.display_window = {spec.full_x, spec.full_y, spec.full_x + spec.full_width - 1,
                              spec.full_y + spec.full_height - 1};
    validate_windows(summary.data_window, summary.display_window, limits);
    for (int c = 0; c < spec.nchannels; ++c) summary.channels.push_back(spec.channel_name(c));
    return summary;
  });
}

}  // namespace rivulet::io
