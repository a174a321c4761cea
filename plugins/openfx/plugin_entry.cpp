// The bundle's two exported symbols and the main entry point (OpenFX 1.4 "The Plug-in
// Binary"): one image-effect plug-in, the suites fetched and checked at load, every action
// dispatched to effect_actions.h with no exception crossing into the host. A failed render
// leaves its message on the instance (message suite V2); the next good render clears it.
#include <cstring>
#include <exception>
#include <string>

#include "effect_actions.h"
#include "host_suites.h"
#include "ofx_api.h"

namespace rivulet::ofx {
namespace {

OfxHost* g_host = nullptr;

void set_host(OfxHost* host) {
  g_host = host;
}

void report(const void* handle, const char* action, const std::string& what) {
  const HostSuites& s = suites();
  if (!s.message || !handle) return;
  const bool render = std::strcmp(action, kOfxImageEffectActionRender) == 0;
  // The effect handle is the message suite's handle for an instance.
  void* effect = const_cast<void*>(handle);
  if (render) {
    s.message->setPersistentMessage(effect, kOfxMessageError, "rivulet.render", "%s", what.c_str());
  } else {
    s.message->message(effect, kOfxMessageError, "rivulet.action", "%s: %s", action, what.c_str());
  }
}

OfxStatus dispatch(const char* action, OfxImageEffectHandle effect, OfxPropertySetHandle in,
                   OfxPropertySetHandle out) {
  auto is = [action](const char* name) { return std::strcmp(action, name) == 0; };
  if (is(kOfxActionDescribe)) return describe(effect);
  if (is(kOfxImageEffectActionDescribeInContext)) return describe_in_context(effect, in);
  if (is(kOfxActionCreateInstance)) return create_instance(effect);
  if (is(kOfxActionDestroyInstance)) return destroy_instance(effect);
  if (is(kOfxActionPurgeCaches)) return purge_caches(effect);
  if (is(kOfxImageEffectActionGetRegionOfDefinition)) return region_of_definition(effect, in, out);
  if (is(kOfxImageEffectActionGetRegionsOfInterest)) return regions_of_interest(effect, in, out);
  if (is(kOfxImageEffectActionGetClipPreferences)) return clip_preferences(effect, out);
  if (is(kOfxImageEffectActionIsIdentity)) return is_identity(effect, in, out);
  if (is(kOfxImageEffectActionRender)) return render(effect, in);
  return kOfxStatReplyDefault;  // instance changed, sequence render, ...: nothing to do
}

OfxStatus main_entry(const char* action, const void* handle, OfxPropertySetHandle in,
                     OfxPropertySetHandle out) {
  if (!action) return kOfxStatErrValue;
  try {
    if (std::strcmp(action, kOfxActionLoad) == 0) {
      std::string missing;
      return fetch_suites(g_host, missing) ? kOfxStatOK : kOfxStatErrMissingHostFeature;
    }
    if (std::strcmp(action, kOfxActionUnload) == 0) return kOfxStatOK;
    if (!suites().property) return kOfxStatErrMissingHostFeature;  // not loaded
    auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
    return dispatch(action, effect, in, out);
  } catch (const OfxCallError& e) {
    report(handle, action, e.what());
    return e.status() == kOfxStatErrMemory ? kOfxStatErrMemory : kOfxStatFailed;
  } catch (const std::bad_alloc&) {
    report(handle, action, "out of memory");
    return kOfxStatErrMemory;
  } catch (const std::exception& e) {
    report(handle, action, e.what());
    return kOfxStatFailed;
  } catch (...) {
    report(handle, action, "unknown error");
    return kOfxStatFailed;
  }
}

OfxPlugin g_plugin = {kOfxImageEffectPluginApi,
                      kOfxImageEffectPluginApiVersion,
                      "org.rivulet.WaterOnGlass",
                      RIVULET_OFX_VERSION_MAJOR,
                      RIVULET_OFX_VERSION_MINOR,
                      set_host,
                      main_entry};

}  // namespace
}  // namespace rivulet::ofx

extern "C" {
__attribute__((visibility("default"))) int OfxGetNumberOfPlugins(void) {
  return 1;
}
__attribute__((visibility("default"))) OfxPlugin* OfxGetPlugin(int nth) {
  return nth == 0 ? &rivulet::ofx::g_plugin : nullptr;
}
}
