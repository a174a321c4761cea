// Description of the effect and its contexts, and instance creation (OpenFX 1.4 "The Describe
// Action", "The Describe In Context Action", "Creating Instances"). See effect_actions.h.
#include <memory>

#include "effect_actions.h"
#include "effect_instance.h"
#include "effect_params.h"
#include "host_suites.h"

namespace rivulet::ofx {

EffectInstance& instance_of(OfxImageEffectHandle effect) {
  void* data = effect_props(effect).get_pointer(kOfxPropInstanceData);
  if (!data) throw OfxCallError("the effect instance has no instance data", kOfxStatErrBadHandle);
  return *static_cast<EffectInstance*>(data);
}

OfxStatus describe(OfxImageEffectHandle descriptor) {
  const Props p = effect_props(descriptor);
  p.set(kOfxPropLabel, "rivulet");
  p.set(kOfxPropShortLabel, "rivulet");
  p.set(kOfxPropLongLabel, "rivulet: water on glass");
  p.set(kOfxPropPluginDescription,
        "Composites the drops of a rivulet simulation over the plate: the plate distorted, "
        "refracted or ray traced through the water of the sim's AOVs (and VDBs), with the wet "
        "film, fog, trails, tint, highlights and defocus of `rivulet comp`.");
  p.set(kOfxImageEffectPluginPropGrouping, "rivulet");
  p.set(kOfxImageEffectPropSupportedContexts, kOfxImageEffectContextFilter, 0);
  p.set(kOfxImageEffectPropSupportedContexts, kOfxImageEffectContextGeneral, 1);
  p.set(kOfxImageEffectPropSupportedPixelDepths, kOfxBitDepthFloat, 0);
  p.set(kOfxImageEffectPropSupportedPixelDepths, kOfxBitDepthShort, 1);
  p.set(kOfxImageEffectPropSupportedPixelDepths, kOfxBitDepthByte, 2);
  p.set(kOfxImageEffectPluginPropSingleInstance, 0);
  p.set(kOfxImageEffectPluginRenderThreadSafety, kOfxImageEffectRenderFullySafe);
  // Frames are composited with TBB inside one render call; the host should not split them.
  p.set(kOfxImageEffectPluginPropHostFrameThreading, 0);
  p.set(kOfxImageEffectPropSupportsMultiResolution, 1);
  p.set(kOfxImageEffectPropSupportsTiles, 1);
  p.set(kOfxImageEffectPropTemporalClipAccess, 0);
  p.set(kOfxImageEffectPropSupportsMultipleClipDepths, 0);
  p.set(kOfxImageEffectPropSupportsMultipleClipPARs, 0);
  p.set(kOfxImageEffectPluginPropFieldRenderTwiceAlways, 0);
  return kOfxStatOK;
}

namespace {

Props define_clip(OfxImageEffectHandle descriptor, const char* name) {
  OfxPropertySetHandle h = nullptr;
  check(suites().effect->clipDefine(descriptor, name, &h), name);
  Props clip(h);
  clip.set(kOfxImageEffectPropSupportedComponents, kOfxImageComponentRGBA, 0);
  clip.set(kOfxImageEffectPropSupportsTiles, 1);
  return clip;
}

}  // namespace

OfxStatus describe_in_context(OfxImageEffectHandle descriptor, OfxPropertySetHandle in_args) {
  const std::string context = Props(in_args).get_string(kOfxImageEffectPropContext);
  if (context != kOfxImageEffectContextFilter && context != kOfxImageEffectContextGeneral) {
    return kOfxStatErrUnsupported;
  }
  define_clip(descriptor, kOfxImageEffectSimpleSourceClipName);
  if (context == kOfxImageEffectContextGeneral) {
    Props holdout = define_clip(descriptor, kHoldoutClipName);
    holdout.set(kOfxImageEffectPropSupportedComponents, kOfxImageComponentAlpha, 1);
    holdout.set(kOfxImageClipPropOptional, 1);
    holdout.set(kOfxImageClipPropIsMask, 1);
  }
  define_clip(descriptor, kOfxImageEffectOutputClipName);
  define_params(descriptor);
  return kOfxStatOK;
}

OfxStatus create_instance(OfxImageEffectHandle effect) {
  auto inst = std::make_unique<EffectInstance>();
  inst->handle = effect;
  const Props p = effect_props(effect);
  inst->context = p.get_string(kOfxImageEffectPropContext);
  check(suites().effect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &inst->source,
                                       nullptr),
        "clipGetHandle Source");
  check(
      suites().effect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &inst->output, nullptr),
      "clipGetHandle Output");
  if (inst->context == kOfxImageEffectContextGeneral) {
    check(suites().effect->clipGetHandle(effect, kHoldoutClipName, &inst->holdout, nullptr),
          "clipGetHandle Holdout");
  }
  p.set(kOfxPropInstanceData, static_cast<void*>(inst.get()));
  inst.release();
  return kOfxStatOK;
}

OfxStatus destroy_instance(OfxImageEffectHandle effect) {
  delete &instance_of(effect);
  effect_props(effect).set(kOfxPropInstanceData, static_cast<void*>(nullptr));
  return kOfxStatOK;
}

OfxStatus purge_caches(OfxImageEffectHandle effect) {
  instance_of(effect).cache.clear();
  return kOfxStatOK;
}

}  // namespace rivulet::ofx
