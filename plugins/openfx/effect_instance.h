/// @file effect_instance.h
/// @brief One instance of the rivulet image effect in a host's node graph: its context, its
/// clips and the cache of what it read (OpenFX 1.4 "Effect Instances"; the pointer is the
/// instance's kOfxPropInstanceData).
#pragma once

#include <string>

#include "ofx_api.h"
#include "water_cache.h"

namespace rivulet::ofx {

/// The general context's optional matte: alpha 1 = no drops there.
inline constexpr const char* kHoldoutClipName = "Holdout";

struct EffectInstance {
  OfxImageEffectHandle handle = nullptr;
  std::string context;  ///< kOfxImageEffectContextFilter or ...General
  OfxImageClipHandle source = nullptr, output = nullptr;
  OfxImageClipHandle holdout = nullptr;  ///< general context only
  WaterCache cache;
};

/// The instance data of an effect handle. Throws OfxCallError when it has none.
EffectInstance& instance_of(OfxImageEffectHandle effect);

}  // namespace rivulet::ofx
