/// @file effect_params.h
/// @brief The image effect's parameters, mirroring `rivulet comp`'s options (docs/cli.md,
/// docs/openfx.md) with the CLI's defaults, on three pages (Water, Look, Camera and colour),
/// and their values at one time as the library's settings. Pixel-sized parameters are in
/// full-resolution pixels; scaled_to_render turns them into pixels of a proxy render.
#pragma once

#include <string>

#include "ofx_api.h"
#include "rivulet/comp/plate_comp.h"

namespace rivulet::ofx {

/// What the Output clip holds.
enum class OutputChoice { beauty, drops, stmap };

/// The parameters' values at one time.
struct EffectParams {
  std::string aov;       ///< AOV sequence (`####`, one digit a `#`)
  std::string vdb;       ///< VDB sequence (raytrace)
  int frame_offset = 0;  ///< AOV frame = host time + offset
  std::string env, env_colorspace;
  std::string ocio;  ///< empty: $OCIO, then the project's config
  std::string plate_colorspace = "scene_linear";
  std::string out_colorspace;  ///< empty: the plate's
  std::string display, view;   ///< a display/view output instead of a colour space
  OutputChoice output = OutputChoice::beauty;
  comp::PlateCompSettings settings;  ///< pixel sizes at full resolution

  int aov_frame(double time) const;
};

/// Defines every parameter and its page on an effect descriptor (describe in context).
void define_params(OfxImageEffectHandle descriptor);

/// Reads the parameters of an instance at `time`. Throws ValueError for values the library
/// refuses (named by the parameter's label).
EffectParams read_params(OfxImageEffectHandle instance, OfxTime time);

/// The settings with the pixel-sized values (film blur and ripple, distort noise) multiplied by
/// the render scale, so a proxy render looks like the full render downscaled.
comp::PlateCompSettings scaled_to_render(const comp::PlateCompSettings& full, double scale);

}  // namespace rivulet::ofx
