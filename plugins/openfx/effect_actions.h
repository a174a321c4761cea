/// @file effect_actions.h
/// @brief The image effect's actions (OpenFX 1.4 "Actions Passed to an Image Effect"), each a
/// function that may throw; plugin_entry.cpp calls them and turns exceptions into status codes
/// and persistent messages at the C boundary.
#pragma once

#include "ofx_api.h"

namespace rivulet::ofx {

OfxStatus describe(OfxImageEffectHandle descriptor);
OfxStatus describe_in_context(OfxImageEffectHandle descriptor, OfxPropertySetHandle in_args);
OfxStatus create_instance(OfxImageEffectHandle effect);
OfxStatus destroy_instance(OfxImageEffectHandle effect);
OfxStatus purge_caches(OfxImageEffectHandle effect);
OfxStatus region_of_definition(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                               OfxPropertySetHandle out_args);
OfxStatus regions_of_interest(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                              OfxPropertySetHandle out_args);
OfxStatus clip_preferences(OfxImageEffectHandle effect, OfxPropertySetHandle out_args);
OfxStatus is_identity(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                      OfxPropertySetHandle out_args);
OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in_args);

}  // namespace rivulet::ofx
