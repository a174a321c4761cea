// Tests of a plate's camera metadata: which attribute wins, non-positive and mistyped values
// skipped, and sensorOverallDimensions deciding the filmback when it is there.
#include "rivulet/io/plate_camera.h"

#include <memory>

#include <OpenEXR/ImfFloatAttribute.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfVecAttribute.h>
#include <gtest/gtest.h>

namespace rivulet::io {
namespace {

template <class A, class V>
void add(Plate& plate, const std::string& name, V value) {
  plate.metadata.push_back({name, std::make_shared<A>(value)});
}

TEST(PlateCamera, NothingKnownWithoutAttributes) {
  const PlateCamera cam = plate_camera(Plate{});
  EXPECT_FALSE(cam.focal_mm);
  EXPECT_FALSE(cam.filmback_mm);
  EXPECT_FALSE(cam.focus_m);
}

TEST(PlateCamera, TheFirstPositiveFocalLengthInOrderWins) {
  Plate plate;
  add<Imf::FloatAttribute>(plate, "focalLength", 85.0f);
  add<Imf::FloatAttribute>(plate, "nominalFocalLength", 0.0f);        // not positive: skipped
  add<Imf::StringAttribute>(plate, "effectiveFocalLength", "50 mm");  // not a float: skipped
  EXPECT_EQ(plate_camera(plate).focal_mm, 85.0);
  add<Imf::FloatAttribute>(plate, "pinholeFocalLength", 24.5f);
  EXPECT_EQ(plate_camera(plate).focal_mm, 24.5);
}

TEST(PlateCamera, SensorDimensionsDecideTheFilmbackWhenPresent) {
  Plate plate;
  add<Imf::FloatAttribute>(plate, "sensorWidth", 23.5f);
  add<Imf::FloatAttribute>(plate, "focus", 3.25f);
  EXPECT_EQ(plate_camera(plate).filmback_mm, 23.5);
  EXPECT_EQ(plate_camera(plate).focus_m, 3.25);
  add<Imf::V2fAttribute>(plate, "sensorOverallDimensions", Imath::V2f(36.7f, 25.54f));
  EXPECT_FLOAT_EQ(static_cast<float>(*plate_camera(plate).filmback_mm), 36.7f);
  Plate zero;
  add<Imf::FloatAttribute>(zero, "filmbackWidth", 30.0f);
  add<Imf::V2fAttribute>(zero, "sensorOverallDimensions", Imath::V2f(0.0f, 0.0f));
  EXPECT_FALSE(plate_camera(zero).filmback_mm);  // present but zero: no filmback from the plate
}

}  // namespace
}  // namespace rivulet::io
