/// @file contact_sheet.h
/// @brief A contact sheet of review frames (`rivulet review --contact-sheet`): thumbnails in a
/// grid, in frame order, each labelled with its frame number when a font is present.
#pragma once

#include <string>
#include <vector>

#include "rivulet/io/review_image.h"

namespace rivulet::io {

class ContactSheet {
 public:
  /// `columns` thumbnails per row, each `thumb_width` pixels wide.
  ContactSheet(int columns, int thumb_width);
  /// Adds a frame (already through the display/view transform). Thumbnails are kept, not the
  /// frames.
  void add(const RgbaImage& frame, const std::string& label);
  std::size_t size() const { return thumbs_.size(); }
  /// The sheet: a dark grey background, a gap of 1/16 of a thumbnail between cells.
  RgbaImage compose() const;

 private:
  int columns_;
  int thumb_width_;
  std::vector<RgbaImage> thumbs_;
};

}  // namespace rivulet::io
