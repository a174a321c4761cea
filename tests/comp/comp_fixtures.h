// Plates and water fields made in code for the compositor's tests.
#pragma once

#include <algorithm>
#include <cmath>

#include <openvdb/openvdb.h>
#include <openvdb/tools/SignedFloodFill.h>

#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/comp/pane_geometry.h"
#include "rivulet/comp/water_field.h"

namespace rivulet::comp::testing {

/// A plate whose red channel rises left to right (x / width), green top to bottom, blue 0.25.
inline io::Plate gradient_plate(int width, int height) {
  io::Plate img = blank_image({0, 0, width - 1, height - 1}, {0, 0, width - 1, height - 1});
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      float* p = img.pixel(x, y);
      p[0] = (x + 0.5f) / width;
      p[1] = (y + 0.5f) / height;
      p[2] = 0.25f;
      p[3] = 1.0f;
    }
  }
  return img;
}

/// A plate whose pixel (x, y) holds red = x, green = y (absolute pixel indices), blue `blue` and
/// alpha 1 over `data`, black outside it.
inline io::Plate coordinate_plate(const io::PixelBox& display, const io::PixelBox& data,
                                  float blue) {
  io::Plate img = blank_image(display, data);
  for (int y = data.min_y; y <= data.max_y; ++y) {
    for (int x = data.min_x; x <= data.max_x; ++x) {
      float* p = img.pixel(x, y);
      p[0] = static_cast<float>(x);
      p[1] = static_cast<float>(y);
      p[2] = blue;
      p[3] = 1.0f;
    }
  }
  return img;
}

/// One spherical cap of base radius `a_m` and contact angle `theta_deg` centred at pane point
/// (cx, cy), on the given side, rasterised into texels (hard edge).
inline void add_cap(WaterField& field, double cx, double cy, double a_m, double theta_deg,
                    sim::DropsSide side) {
  const double theta = theta_deg * M_PI / 180.0;
  const double radius = a_m / std::sin(theta);
  const double centre_below = radius * std::cos(theta);  // sphere centre below the glass face
  const double tw = field.pane_width_m() / field.width();
  const double th = field.pane_height_m() / field.height();
  const double sign = side == sim::DropsSide::Far ? -1.0 : 1.0;
  for (int j = 0; j < field.height(); ++j) {
    for (int i = 0; i < field.width(); ++i) {
      const double x = (i + 0.5) * tw, y = field.pane_height_m() - (j + 0.5) * th;
      const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
      if (r2 >= a_m * a_m) continue;
      const double zs = std::sqrt(radius * radius - r2);  // sphere height above its centre
      WaterTexel t = field.at(i, j);
      t.coverage = 1;
      t.thickness_m = static_cast<float>(zs - centre_below);
      t.nx = static_cast<float>((x - cx) / radius);
      t.ny = static_cast<float>((y - cy) / radius);
      t.nz = static_cast<float>(sign * zs / radius);
      field.set(i, j, t);
    }
  }
}

/// Writes into `grid` the level set of a spherical cap of base radius a and contact angle theta
/// on the glass face z = face, on the side `sign` (-1: below the face, far side):
/// SDF = max(sphere, half-space), kept where it is closer than the grid's background.
inline void add_cap_level_set(openvdb::FloatGrid& grid, double cx, double cy, double face, double a,
                              double theta_deg, double sign) {
  const double voxel = grid.voxelSize()[0];
  const double theta = theta_deg * M_PI / 180.0;
  const double radius = a / std::sin(theta);
  const openvdb::Vec3d centre(cx, cy, face - sign * radius * std::cos(theta));
  const float band = grid.background();
  auto acc = grid.getAccessor();
  const int n = static_cast<int>(std::ceil((a + 4 * voxel) / voxel));
  const int k0 = static_cast<int>(std::floor(face / voxel));
  const int ci = static_cast<int>(std::lround(cx / voxel)),
            cj = static_cast<int>(std::lround(cy / voxel));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      for (int k = -n; k <= n; ++k) {
        const openvdb::Coord c(ci + i, cj + j, k0 + k);
        const openvdb::Vec3d p = grid.transform().indexToWorld(c);
        const double sphere = (p - centre).length() - radius;
        const double half = sign * (face - p.z());  // > 0 on the glass side
        const float d = static_cast<float>(std::max(sphere, half));
        if (std::abs(d) < band && d < acc.getValue(c)) acc.setValue(c, d);
      }
    }
  }
}

/// An empty level-set grid with a 3-voxel band.
inline openvdb::FloatGrid::Ptr level_set_grid(double voxel) {
  openvdb::initialize();
  auto grid = openvdb::FloatGrid::create(static_cast<float>(3 * voxel));
  grid->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
  grid->setGridClass(openvdb::GRID_LEVEL_SET);
  return grid;
}

/// One cap's level set (see add_cap_level_set), flood-filled.
inline openvdb::FloatGrid::Ptr cap_level_set(double cx, double cy, double face, double a,
                                             double theta_deg, double sign, double voxel) {
  auto grid = level_set_grid(voxel);
  add_cap_level_set(*grid, cx, cy, face, a, theta_deg, sign);
  openvdb::tools::signedFloodFill(grid->tree());
  return grid;
}

inline GlassSpec glass(double w, double h, sim::DropsSide side = sim::DropsSide::Far) {
  GlassSpec g;
  g.pane_width_m = w;
  g.pane_height_m = h;
  g.side = side;
  return g;
}

}  // namespace rivulet::comp::testing
