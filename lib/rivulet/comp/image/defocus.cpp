// Separable repeated box blur for drop defocus. See defocus.h.
#include "rivulet/comp/image/defocus.h"

#include <cmath>
#include <vector>

#include <oneapi/tbb/parallel_for.h>

namespace rivulet::comp {

namespace {

// One box pass of half-width r over `n` RGBA samples spaced `stride` floats apart.
void box_pass(float* data, int n, std::size_t stride, int r, std::vector<double>& scratch) {
  scratch.assign(static_cast<std::size_t>(n) * 4, 0.0);
  double sum[4] = {0, 0, 0, 0};
  auto value = [&](int i, int k) -> double {
    return (i < 0 || i >= n) ? 0.0 : data[static_cast<std::size_t>(i) * stride + k];
  };
  for (int i = -r; i <= r; ++i) {
    for (int k = 0; k < 4; ++k) sum[k] += value(i, k);
  }
  const double norm = 1.0 / (2 * r + 1);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      scratch[static_cast<std::size_t>(i) * 4 + k] = sum[k] * norm;
      sum[k] += value(i + r + 1, k) - value(i - r, k);
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 4; ++k) {
      data[static_cast<std::size_t>(i) * stride + k] =
          static_cast<float>(scratch[static_cast<std::size_t>(i) * 4 + k]);
    }
  }
}

}  // namespace

void defocus_blur(io::Plate& image, double diameter_px) {
  if (!(diameter_px >= 1.0) || image.data_window.empty()) return;
  // Two boxes of width w make a tent of base 2w - 1; match it to the circle's diameter.
  const int r = std::max(1, static_cast<int>(std::lround(diameter_px / 4.0)));
  const int w = box_width(image.data_window), h = box_height(image.data_window);
  for (int pass = 0; pass < 2; ++pass) {
    tbb::parallel_for(0, h, [&](int y) {
      std::vector<double> scratch;
      box_pass(image.rgba.data() + static_cast<std::size_t>(y) * w * 4, w, 4, r, scratch);
    });
    tbb::parallel_for(0, w, [&](int x) {
      std::vector<double> scratch;
      box_pass(image.rgba.data() + static_cast<std::size_t>(x) * 4, h,
               static_cast<std::size_t>(w) * 4, r, scratch);
    });
  }
}

}  // namespace rivulet::comp
