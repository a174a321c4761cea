// The image effect's render-time actions (OpenFX 1.4 "Image Effect Actions"): region of
// definition and regions of interest, clip preferences, is-identity and render. See
// effect_actions.h.
#include <optional>
#include <string>

#include "effect_actions.h"
#include "effect_instance.h"
#include "effect_params.h"
#include "host_image.h"
#include "host_suites.h"
#include "rivulet/comp/image/pixel_boxes.h"
#include "rivulet/comp/plate_comp.h"

namespace rivulet::ofx {
namespace {

OfxRectD source_rod(const EffectInstance& inst, OfxTime time) {
  OfxRectD rod{0, 0, 0, 0};
  check(suites().effect->clipGetRegionOfDefinition(inst.source, time, &rod),
        "clipGetRegionOfDefinition Source");
  return rod;
}

Props clip_props(OfxImageClipHandle clip) {
  OfxPropertySetHandle h = nullptr;
  check(suites().effect->clipGetPropertySet(clip, &h), "clipGetPropertySet");
  return Props(h);
}

double source_pixel_aspect(const EffectInstance& inst) {
  double par = 1.0;
  const Props p = clip_props(inst.source);
  if (suites().property->propGetDouble(p.handle(), kOfxImagePropPixelAspectRatio, 0, &par) !=
          kOfxStatOK ||
      !(par > 0)) {
    par = 1.0;
  }
  return par;
}

bool holdout_connected(const EffectInstance& inst) {
  return inst.holdout && clip_props(inst.holdout).int_or(kOfxImageClipPropConnected, 0) != 0;
}

std::vector<const io::AovImage*> history_of(const FrameInputs& inputs) {
  std::vector<const io::AovImage*> out;
  for (const auto& a : inputs.history) out.push_back(a.get());
  return out;
}

// The layer the Output clip shows, as premultiplied RGBA over the frame.
io::Plate chosen_output(comp::CompResult& result, OutputChoice output) {
  if (output == OutputChoice::drops) return std::move(result.drops);
  if (output == OutputChoice::beauty) return std::move(result.beauty);
  io::Plate st = comp::blank_image(result.beauty.display_window, result.beauty.data_window);
  for (std::size_t i = 0; i < result.stmap.size() / 2; ++i) {
    st.rgba[i * 4 + 0] = result.stmap[i * 2 + 0];
    st.rgba[i * 4 + 1] = result.stmap[i * 2 + 1];
    st.rgba[i * 4 + 3] = 1.0f;
  }
  return st;
}

}  // namespace

OfxStatus region_of_definition(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                               OfxPropertySetHandle out_args) {
  const EffectInstance& inst = instance_of(effect);
  const OfxRectD rod = source_rod(inst, Props(in_args).get_double(kOfxPropTime));
  Props(out_args).set_doubles(kOfxImageEffectPropRegionOfDefinition, &rod.x1, 4);
  return kOfxStatOK;
}

OfxStatus regions_of_interest(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                              OfxPropertySetHandle out_args) {
  const EffectInstance& inst = instance_of(effect);
  const Props in(in_args);
  // Refraction and the film's blur read the plate anywhere: ask for all of it.
  const OfxRectD rod = source_rod(inst, in.get_double(kOfxPropTime));
  const std::string source =
      std::string(kOfxImageClipPropRoIPrefix) + kOfxImageEffectSimpleSourceClipName;
  Props(out_args).set_doubles(source.c_str(), &rod.x1, 4);
  if (inst.holdout) {  // the matte only where the output is asked for
    OfxRectD roi{0, 0, 0, 0};
    in.get_doubles(kOfxImageEffectPropRegionOfInterest, &roi.x1, 4);
    const std::string holdout = std::string(kOfxImageClipPropRoIPrefix) + kHoldoutClipName;
    Props(out_args).set_doubles(holdout.c_str(), &roi.x1, 4);
  }
  return kOfxStatOK;
}

OfxStatus clip_preferences(OfxImageEffectHandle, OfxPropertySetHandle out_args) {
  const Props out(out_args);
  const std::string output =
      std::string(kOfxImageClipPropComponentsPrefix) + kOfxImageEffectOutputClipName;
  out.set(output.c_str(), kOfxImageComponentRGBA);
  out.set(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
  // The water changes every frame even over a still plate.
  out.set(kOfxImageEffectFrameVarying, 1);
  return kOfxStatOK;
}

OfxStatus is_identity(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                      OfxPropertySetHandle out_args) {
  EffectInstance& inst = instance_of(effect);
  const OfxTime time = Props(in_args).get_double(kOfxPropTime);
  try {
    const EffectParams params = read_params(effect, time);
    if (params.output != OutputChoice::beauty || params.settings.look.fog > 0 ||
        !params.display.empty()) {
      return kOfxStatReplyDefault;
    }
    const FrameInputs inputs = inst.cache.inputs(params, params.aov_frame(time));
    const std::string out_space =
        params.out_colorspace.empty() ? params.plate_colorspace : params.out_colorspace;
    if (inputs.colors->canonical_name(out_space) !=
        inputs.colors->canonical_name(params.plate_colorspace)) {
      return kOfxStatReplyDefault;
    }
    const comp::WaterField water =
        comp::frame_water(history_of(inputs), params.settings, inputs.aov_path);
    for (int j = 0; j < water.height(); ++j) {
      for (int i = 0; i < water.width(); ++i) {
        if (water.wet(i, j)) return kOfxStatReplyDefault;
      }
    }
  } catch (const std::exception&) {
    return kOfxStatReplyDefault;  // the render says what is wrong
  }
  const Props out(out_args);
  out.set(kOfxPropName, kOfxImageEffectSimpleSourceClipName);
  out.set(kOfxPropTime, time);
  return kOfxStatOK;
}

OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  EffectInstance& inst = instance_of(effect);
  const Props in(in_args);
  const OfxTime time = in.get_double(kOfxPropTime);
  double scale[2] = {1, 1};
  in.get_doubles(kOfxImageEffectPropRenderScale, scale, 2);
  OfxRectI window{0, 0, 0, 0};
  in.get_ints(kOfxImageEffectPropRenderWindow, &window.x1, 4);

  const EffectParams params = read_params(effect, time);
  const FrameInputs inputs = inst.cache.inputs(params, params.aov_frame(time));
  const double par = source_pixel_aspect(inst);
  const OfxRectI frame = frame_in_pixels(source_rod(inst, time), scale[0], scale[1], par);
  io::Plate plate;
  {
    const HostImage source(inst.source, time);
    plate = to_plate(source, frame);
  }
  plate.pixel_aspect = static_cast<float>(par);
  std::optional<io::Plate> holdout;
  if (holdout_connected(inst)) {
    const HostImage matte(inst.holdout, time);
    holdout = to_plate(matte, frame);
  }
  comp::PlateCompSettings settings = scaled_to_render(params.settings, scale[0]);
  settings.look.environment = inputs.environment;
  const comp::WaterField water = comp::frame_water(history_of(inputs), settings, inputs.aov_path);
  comp::CompResult result = comp::composite_plate_in(
      std::move(plate), *inputs.colors, params.plate_colorspace,
      comp::ColorTarget{params.out_colorspace, params.display, params.view}, water,
      inputs.history.back()->header, settings, inputs.mesh, holdout ? &*holdout : nullptr);
  const io::Plate shown = chosen_output(result, params.output);
  const HostImage output(inst.output, time);
  write_plate(shown, frame, window, output);
  suites().message->clearPersistentMessage(effect);
  return kOfxStatOK;
}

}  // namespace rivulet::ofx
