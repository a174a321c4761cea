// Camera metadata of a plate from its OpenEXR-typed attributes (ImfStandardAttributes.h names).
#include "rivulet/io/plate_camera.h"

#include <initializer_list>

#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>

namespace rivulet::io {

namespace {

// The first of `names` that is a float attribute with a positive value.
std::optional<double> positive_float(const Plate& plate, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const PlateAttribute* a = plate.find_attribute(n);
    if (!a || !a->value) continue;
    if (auto f = dynamic_cast<const Imf::FloatAttribute*>(a->value.get())) {
      if (f->value() > 0) return f->value();
    }
  }
  return std::nullopt;
}

}  // namespace

PlateCamera plate_camera(const Plate& plate) {
  PlateCamera cam;
  cam.focal_mm = positive_float(plate, {"pinholeFocalLength", "effectiveFocalLength",
                                        "nominalFocalLength", "lensFocalLength", "focalLength"});
  if (const PlateAttribute* a = plate.find_attribute("sensorOverallDimensions")) {
    if (auto v = dynamic_cast<const Imf::V2fAttribute*>(a->value.get())) {
      if (v->value().x > 0) cam.filmback_mm = v->value().x;
    }
  } else {
    cam.filmback_mm = positive_float(plate, {"filmbackWidth", "sensorWidth"});
  }
  cam.focus_m = positive_float(plate, {"focus"});
  return cam;
}

}  // namespace rivulet::io
