// Contact sheets of review frames: OIIO-resized thumbnails pasted into a grid.
#include "rivulet/io/contact_sheet.h"

#include <algorithm>

#include "rivulet/core/error.h"

namespace rivulet::io {

ContactSheet::ContactSheet(int columns, int thumb_width)
    : columns_(std::max(1, columns)), thumb_width_(std::max(16, thumb_width)) {}

void ContactSheet::add(const RgbaImage& frame, const std::string& label) {
  RgbaImage thumb = resized(frame, thumb_width_);
  if (!label.empty() && !burn_in_font().empty()) burn_in(thumb, {label}, TextCorner::TopLeft);
  thumbs_.push_back(std::move(thumb));
}

RgbaImage ContactSheet::compose() const {
  if (thumbs_.empty()) throw ValueError("contact sheet: no frames were added");
  int cell_h = 0;
  for (const auto& t : thumbs_) cell_h = std::max(cell_h, t.height);
  const int gap = std::max(2, thumb_width_ / 16);
  const int columns = std::min<int>(columns_, int(thumbs_.size()));
  const int rows = int((thumbs_.size() + columns - 1) / columns);
  RgbaImage sheet;
  sheet.width = columns * thumb_width_ + (columns + 1) * gap;
  sheet.height = rows * cell_h + (rows + 1) * gap;
  sheet.rgba.assign(std::size_t(sheet.width) * sheet.height * 4, 0.0f);
  for (std::size_t i = 0; i < sheet.rgba.size(); i += 4) {
    sheet.rgba[i] = sheet.rgba[i + 1] = sheet.rgba[i + 2] = 0.05f;
    sheet.rgba[i + 3] = 1.0f;
  }
  for (std::size_t n = 0; n < thumbs_.size(); ++n) {
    const RgbaImage& t = thumbs_[n];
    const int x0 = gap + int(n % columns) * (thumb_width_ + gap);
    const int y0 = gap + int(n / columns) * (cell_h + gap);
    for (int y = 0; y < t.height; ++y) {
      std::copy_n(t.pixel(0, y), std::size_t(t.width) * 4, sheet.pixel(x0, y0 + y));
    }
  }
  return sheet;
}

}  // namespace rivulet::io
