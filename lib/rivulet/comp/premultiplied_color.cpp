// Un-premultiply, OCIO transform, premultiply. See premultiplied_color.h.
#include "rivulet/comp/premultiplied_color.h"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>

#include "rivulet/io/plate_reader.h"

namespace rivulet::comp {

namespace {

void scale_by_alpha(io::Plate& image, bool divide) {
  const std::size_t n = image.rgba.size() / 4;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 8192),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        float* p = image.rgba.data() + i * 4;
                        const float a = p[3];
                        if (!(a > 0) || a == 1.0f) continue;
                        const float k = divide ? 1.0f / a : a;
                        p[0] *= k;
                        p[1] *= k;
                        p[2] *= k;
                      }
                    });
}

}  // namespace

long convert_premultiplied(io::Plate& image, bool premultiplied, const color::ColorSystem& colors,
                           const std::string& from, const ColorTarget& to) {
  if (image.rgba.empty()) return 0;
  const bool display = !to.display.empty();
  if (!display && colors.canonical_name(from) == colors.canonical_name(to.colorspace)) return 0;
  if (premultiplied) scale_by_alpha(image, true);
  const long w = image.data_window.width(), h = image.data_window.height();
  if (display) {
    colors.display_view(image.rgba.data(), w, h, 4, from, to.display, to.view);
  } else {
    colors.convert(image.rgba.data(), w, h, 4, from, to.colorspace);
  }
  const long replaced = io::replace_nonfinite(image.rgba);
  if (premultiplied) scale_by_alpha(image, false);
  return replaced;
}

}  // namespace rivulet::comp
