// Plate metadata helpers: lookup and writing the carried attributes back into an OpenEXR header.
#include "rivulet/io/plate.h"

#include <fmt/format.h>

namespace rivulet::io {

std::string to_string(const PixelBox& box) {
  return fmt::format("({} {}) - ({} {})", box.min_x, box.min_y, box.max_x, box.max_y);
}

const PlateAttribute* Plate::find_attribute(const std::string& name) const {
  for (const auto& a : metadata) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

void copy_metadata_to(const Plate& plate, Imf::Header& header, bool include_chromaticities) {
  for (const auto& a : plate.metadata) {
    if (!a.value || (!include_chromaticities && a.name == "chromaticities")) continue;
    header.insert(a.name, *a.value);
  }
}

}  // namespace rivulet::io
