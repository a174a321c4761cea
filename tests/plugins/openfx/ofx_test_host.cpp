// The test host: the parameter, image effect, memory, multithread and message suites
// and the action sequence (the property suite is in ofx_test_properties.cpp, images in
// ofx_test_buffer.cpp). See ofx_test_host.h.
#include "ofx_test_host.h"

#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <thread>

using rivulet::ofx::testing::HostBuffer;
using rivulet::ofx::testing::property_suite;
using rivulet::ofx::testing::PropertySet;

// --- Parameters, clips, effects -----------------------------------------------------------

struct OfxParamStruct {
  std::string type, name;
  PropertySet props;
  std::vector<double> d{0, 0, 0};
  int i = 0;
  std::string s;
};

struct OfxParamSetStruct {
  std::map<std::string, std::unique_ptr<OfxParamStruct>> params;
  std::vector<std::string> order;
  PropertySet props;
};

struct OfxImageClipStruct {
  std::string name;
  PropertySet props;
  std::optional<HostBuffer> image;  ///< an input's pixels for every time
  std::optional<OfxRectD> rod;      ///< its region of definition (canonical)
};

namespace rivulet::ofx::testing {

struct Host::State {
  PropertySet host_props;
  std::unique_ptr<OfxImageEffectStruct> descriptor;
  std::map<std::string, std::unique_ptr<OfxImageEffectStruct>> contexts;
  OfxHost host{};
  std::mutex mutex;
  std::vector<std::string> messages;
  bool offer_suites = true;
};

struct Instance::Effect {
  OfxImageEffectStruct* handle = nullptr;
};

}  // namespace rivulet::ofx::testing

struct OfxImageEffectStruct {
  OfxImageEffectStruct() = default;
  OfxImageEffectStruct(const OfxImageEffectStruct&) = delete;
  PropertySet props;
  OfxParamSetStruct params;
  std::map<std::string, std::unique_ptr<OfxImageClipStruct>> clips;
  std::mutex mutex;
  std::string persistent_message;
  int live_images = 0;
};

namespace {

using rivulet::ofx::testing::Host;

// The Output image of the render running on this thread (two threads may render at once).
thread_local HostBuffer* t_output = nullptr;
thread_local bool t_spawned = false;
thread_local unsigned int t_thread_index = 0;
Host::State* g_state = nullptr;

OfxStatus param_define(OfxParamSetHandle set, const char* type, const char* name,
                       OfxPropertySetHandle* props) {
  if (!set || !type || !name) return kOfxStatErrBadHandle;
  if (set->params.count(name)) return kOfxStatErrExists;
  auto p = std::make_unique<OfxParamStruct>();
  p->type = type;
  p->name = name;
  p->props.set_string(kOfxParamPropType, type);
  p->props.set_string(kOfxPropName, name);
  if (props) *props = &p->props;
  set->order.push_back(name);
  set->params[name] = std::move(p);
  return kOfxStatOK;
}

OfxStatus param_get_handle(OfxParamSetHandle set, const char* name, OfxParamHandle* param,
                           OfxPropertySetHandle* props) {
  if (!set || !name) return kOfxStatErrBadHandle;
  auto it = set->params.find(name);
  if (it == set->params.end()) return kOfxStatErrUnknown;
  if (param) *param = it->second.get();
  if (props) *props = &it->second->props;
  return kOfxStatOK;
}

OfxStatus param_set_get_property_set(OfxParamSetHandle set, OfxPropertySetHandle* props) {
  if (!set || !props) return kOfxStatErrBadHandle;
  *props = &set->props;
  return kOfxStatOK;
}

OfxStatus param_get_property_set(OfxParamHandle param, OfxPropertySetHandle* props) {
  if (!param || !props) return kOfxStatErrBadHandle;
  *props = &param->props;
  return kOfxStatOK;
}

OfxStatus get_from(OfxParamHandle p, va_list args) {
  const std::string& t = p->type;
  if (t == kOfxParamTypeDouble) {
    *va_arg(args, double*) = p->d[0];
  } else if (t == kOfxParamTypeRGB) {
    for (int k = 0; k < 3; ++k) *va_arg(args, double*) = p->d[static_cast<std::size_t>(k)];
  } else if (t == kOfxParamTypeInteger || t == kOfxParamTypeChoice || t == kOfxParamTypeBoolean) {
    *va_arg(args, int*) = p->i;
  } else if (t == kOfxParamTypeString) {
    *va_arg(args, char**) = const_cast<char*>(p->s.c_str());
  } else {
    return kOfxStatErrUnsupported;
  }
  return kOfxStatOK;
}

OfxStatus param_get_value(OfxParamHandle p, ...) {
  if (!p) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, p);
  const OfxStatus s = get_from(p, args);
  va_end(args);
  return s;
}

// Values do not animate in this host: every time has the one value.
OfxStatus param_get_value_at_time(OfxParamHandle p, OfxTime time, ...) {
  if (!p) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, time);
  const OfxStatus s = get_from(p, args);
  va_end(args);
  return s;
}

OfxStatus param_unsupported_time(OfxParamHandle, OfxTime, ...) {
  return kOfxStatErrUnsupported;
}
OfxStatus param_unsupported_integral(OfxParamHandle, OfxTime, OfxTime, ...) {
  return kOfxStatErrUnsupported;
}
OfxStatus param_unsupported(OfxParamHandle, ...) {
  return kOfxStatErrUnsupported;
}
OfxStatus param_num_keys(OfxParamHandle, unsigned int* n) {
  *n = 0;
  return kOfxStatOK;
}
OfxStatus param_key_time(OfxParamHandle, unsigned int, OfxTime*) {
  return kOfxStatErrBadIndex;
}
OfxStatus param_key_index(OfxParamHandle, OfxTime, int, int*) {
  return kOfxStatFailed;
}
OfxStatus param_delete_key(OfxParamHandle, OfxTime) {
  return kOfxStatErrBadIndex;
}
OfxStatus param_delete_all_keys(OfxParamHandle) {
  return kOfxStatOK;
}
OfxStatus param_copy(OfxParamHandle, OfxParamHandle, OfxTime, const OfxRangeD*) {
  return kOfxStatErrUnsupported;
}
OfxStatus param_edit_begin(OfxParamSetHandle, const char*) {
  return kOfxStatOK;
}
OfxStatus param_edit_end(OfxParamSetHandle) {
  return kOfxStatOK;
}

const OfxParameterSuiteV1 kParameterSuite = {param_define,
                                             param_get_handle,
                                             param_set_get_property_set,
                                             param_get_property_set,
                                             param_get_value,
                                             param_get_value_at_time,
                                             param_unsupported_time,
                                             param_unsupported_integral,
                                             param_unsupported,
                                             param_unsupported_time,
                                             param_num_keys,
                                             param_key_time,
                                             param_key_index,
                                             param_delete_key,
                                             param_delete_all_keys,
                                             param_copy,
                                             param_edit_begin,
                                             param_edit_end};

// --- Image effect suite ---------------------------------------------------------------------

OfxStatus get_property_set(OfxImageEffectHandle e, OfxPropertySetHandle* props) {
  if (!e || !props) return kOfxStatErrBadHandle;
  *props = &e->props;
  return kOfxStatOK;
}
OfxStatus get_param_set(OfxImageEffectHandle e, OfxParamSetHandle* set) {
  if (!e || !set) return kOfxStatErrBadHandle;
  *set = &e->params;
  return kOfxStatOK;
}
OfxStatus clip_define(OfxImageEffectHandle e, const char* name, OfxPropertySetHandle* props) {
  if (!e || !name) return kOfxStatErrBadHandle;
  auto clip = std::make_unique<OfxImageClipStruct>();
  clip->name = name;
  clip->props.set_string(kOfxPropName, name);
  clip->props.set_string(kOfxPropType, kOfxTypeClip);
  if (props) *props = &clip->props;
  e->clips[name] = std::move(clip);
  return kOfxStatOK;
}
OfxStatus clip_get_handle(OfxImageEffectHandle e, const char* name, OfxImageClipHandle* clip,
                          OfxPropertySetHandle* props) {
  if (!e || !name) return kOfxStatErrBadHandle;
  auto it = e->clips.find(name);
  if (it == e->clips.end()) return kOfxStatErrUnknown;
  if (clip) *clip = it->second.get();
  if (props) *props = &it->second->props;
  return kOfxStatOK;
}
OfxStatus clip_get_property_set(OfxImageClipHandle clip, OfxPropertySetHandle* props) {
  if (!clip || !props) return kOfxStatErrBadHandle;
  *props = &clip->props;
  return kOfxStatOK;
}

// An image property set over `buffer`, owned by the plug-in until clipReleaseImage.
PropertySet* image_props(const HostBuffer& buffer, const std::string& premult) {
  auto* p = new PropertySet;
  p->set_string(kOfxPropType, kOfxTypeImage);
  p->set_pointer(kOfxImagePropData, const_cast<unsigned char*>(buffer.bytes.data()));
  const int b[4] = {buffer.bounds.x1, buffer.bounds.y1, buffer.bounds.x2, buffer.bounds.y2};
  for (int k = 0; k < 4; ++k) {
    p->set_int(kOfxImagePropBounds, b[k], k);
    p->set_int(kOfxImagePropRegionOfDefinition, b[k], k);
  }
  p->set_int(kOfxImagePropRowBytes, buffer.row_bytes());
  p->set_string(kOfxImageEffectPropPixelDepth, buffer.depth);
  p->set_string(kOfxImageEffectPropComponents,
                buffer.components == 1 ? kOfxImageComponentAlpha : kOfxImageComponentRGBA);
  p->set_string(kOfxImageEffectPropPreMultiplication, premult);
  p->set_double(kOfxImagePropPixelAspectRatio, 1.0);
  p->set_string(kOfxImagePropField, kOfxImageFieldNone);
  return p;
}

OfxImageEffectStruct* owner_of(OfxImageClipHandle clip);

OfxStatus clip_get_image(OfxImageClipHandle clip, OfxTime, const OfxRectD*,
                         OfxPropertySetHandle* image) {
  if (!clip || !image) return kOfxStatErrBadHandle;
  const HostBuffer* buffer = nullptr;
  if (clip->name == kOfxImageEffectOutputClipName) {
    buffer = t_output;
  } else if (clip->image) {
    buffer = &*clip->image;
  }
  if (!buffer) return kOfxStatFailed;
  *image = image_props(*buffer, clip->props.get_string(kOfxImageEffectPropPreMultiplication));
  if (OfxImageEffectStruct* e = owner_of(clip)) {
    std::lock_guard<std::mutex> lock(e->mutex);
    ++e->live_images;
  }
  (*image)->set_pointer("rivulet.test.clip", clip);
  return kOfxStatOK;
}
OfxStatus clip_release_image(OfxPropertySetHandle image) {
  if (!image) return kOfxStatErrBadHandle;
  void* clip = nullptr;
  property_suite().propGetPointer(image, "rivulet.test.clip", 0, &clip);
  if (OfxImageEffectStruct* e = owner_of(static_cast<OfxImageClipHandle>(clip))) {
    std::lock_guard<std::mutex> lock(e->mutex);
    --e->live_images;
  }
  delete image;
  return kOfxStatOK;
}
OfxStatus clip_get_rod(OfxImageClipHandle clip, OfxTime, OfxRectD* bounds) {
  if (!clip || !bounds) return kOfxStatErrBadHandle;
  if (!clip->image) {
    *bounds = {0, 0, 0, 0};
    return kOfxStatOK;
  }
  const OfxRectI& b = clip->image->bounds;
  *bounds = clip->rod.value_or(OfxRectD{double(b.x1), double(b.y1), double(b.x2), double(b.y2)});
  return kOfxStatOK;
}
int effect_abort(OfxImageEffectHandle) {
  return 0;
}
OfxStatus image_memory_alloc(OfxImageEffectHandle, size_t n, OfxImageMemoryHandle* h) {
  *h = reinterpret_cast<OfxImageMemoryHandle>(std::malloc(n));
  return *h ? kOfxStatOK : kOfxStatErrMemory;
}
OfxStatus image_memory_free(OfxImageMemoryHandle h) {
  std::free(h);
  return kOfxStatOK;
}
OfxStatus image_memory_lock(OfxImageMemoryHandle h, void** p) {
  *p = h;
  return kOfxStatOK;
}
OfxStatus image_memory_unlock(OfxImageMemoryHandle) {
  return kOfxStatOK;
}

const OfxImageEffectSuiteV1 kImageEffectSuite = {
    get_property_set,      get_param_set,      clip_define,        clip_get_handle,
    clip_get_property_set, clip_get_image,     clip_release_image, clip_get_rod,
    effect_abort,          image_memory_alloc, image_memory_free,  image_memory_lock,
    image_memory_unlock};

// --- Memory, multithread, message -------------------------------------------------------------

OfxStatus memory_alloc(void*, size_t n, void** p) {
  *p = std::malloc(n);
  return *p ? kOfxStatOK : kOfxStatErrMemory;
}
OfxStatus memory_free(void* p) {
  std::free(p);
  return kOfxStatOK;
}
const OfxMemorySuiteV1 kMemorySuite = {memory_alloc, memory_free};

OfxStatus multi_thread(OfxThreadFunctionV1 func, unsigned int n, void* arg) {
  std::vector<std::thread> threads;
  for (unsigned int i = 0; i < n; ++i) {
    threads.emplace_back([=] {
      t_spawned = true;
      t_thread_index = i;
      func(i, n, arg);
    });
  }
  for (auto& t : threads) t.join();
  return kOfxStatOK;
}
OfxStatus num_cpus(unsigned int* n) {
  *n = std::max(1u, std::thread::hardware_concurrency());
  return kOfxStatOK;
}
OfxStatus thread_index(unsigned int* i) {
  *i = t_thread_index;
  return kOfxStatOK;
}
int is_spawned() {
  return t_spawned ? 1 : 0;
}
OfxStatus mutex_create(OfxMutexHandle* m, int) {
  *m = reinterpret_cast<OfxMutexHandle>(new std::recursive_mutex);
  return kOfxStatOK;
}
OfxStatus mutex_destroy(const OfxMutexHandle m) {
  delete reinterpret_cast<std::recursive_mutex*>(m);
  return kOfxStatOK;
}
OfxStatus mutex_lock(const OfxMutexHandle m) {
  reinterpret_cast<std::recursive_mutex*>(m)->lock();
  return kOfxStatOK;
}
OfxStatus mutex_unlock(const OfxMutexHandle m) {
  reinterpret_cast<std::recursive_mutex*>(m)->unlock();
  return kOfxStatOK;
}
OfxStatus mutex_try_lock(const OfxMutexHandle m) {
  return reinterpret_cast<std::recursive_mutex*>(m)->try_lock() ? kOfxStatOK : kOfxStatFailed;
}
const OfxMultiThreadSuiteV1 kMultiThreadSuite = {multi_thread, num_cpus,     thread_index,
                                                 is_spawned,   mutex_create, mutex_destroy,
                                                 mutex_lock,   mutex_unlock, mutex_try_lock};

std::string vformat(const char* format, va_list args) {
  char text[4096];
  std::vsnprintf(text, sizeof text, format, args);
  return text;
}
OfxStatus message(void*, const char* type, const char*, const char* format, ...) {
  va_list args;
  va_start(args, format);
  const std::string text = std::string(type) + ": " + vformat(format, args);
  va_end(args);
  if (g_state) {
    std::lock_guard<std::mutex> lock(g_state->mutex);
    g_state->messages.push_back(text);
  }
  return kOfxStatOK;
}
OfxStatus set_persistent_message(void* handle, const char* type, const char*, const char* format,
                                 ...) {
  auto* e = static_cast<OfxImageEffectStruct*>(handle);
  if (!e) return kOfxStatErrBadHandle;
  va_list args;
  va_start(args, format);
  const std::string text = std::string(type) + ": " + vformat(format, args);
  va_end(args);
  std::lock_guard<std::mutex> lock(e->mutex);
  e->persistent_message = text;
  return kOfxStatOK;
}
OfxStatus clear_persistent_message(void* handle) {
  auto* e = static_cast<OfxImageEffectStruct*>(handle);
  if (!e) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(e->mutex);
  e->persistent_message.clear();
  return kOfxStatOK;
}
const OfxMessageSuiteV2 kMessageSuite = {message, set_persistent_message, clear_persistent_message};

const void* fetch_suite(OfxPropertySetHandle, const char* name, int version) {
  if (g_state && !g_state->offer_suites) return nullptr;
  const std::string n = name ? name : "";
  if (n == kOfxPropertySuite && version == 1) return &rivulet::ofx::testing::property_suite();
  if (n == kOfxImageEffectSuite && version == 1) return &kImageEffectSuite;
  if (n == kOfxParameterSuite && version == 1) return &kParameterSuite;
  if (n == kOfxMemorySuite && version == 1) return &kMemorySuite;
  if (n == kOfxMultiThreadSuite && version == 1) return &kMultiThreadSuite;
  if (n == kOfxMessageSuite && version == 2) return &kMessageSuite;
  return nullptr;
}

// Effects by clip, for counting live images.
std::mutex g_owner_mutex;
std::map<OfxImageClipHandle, OfxImageEffectStruct*> g_owners;

OfxImageEffectStruct* owner_of(OfxImageClipHandle clip) {
  std::lock_guard<std::mutex> lock(g_owner_mutex);
  auto it = g_owners.find(clip);
  return it == g_owners.end() ? nullptr : it->second;
}

}  // namespace

namespace rivulet::ofx::testing {

// --- Host -----------------------------------------------------------------------------------

namespace {

using GetPlugin = OfxPlugin* (*)(int);
using GetCount = int (*)();

void* open_bundle(const std::string& path, OfxPlugin** plugin) {
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) throw std::runtime_error("dlopen " + path + ": " + dlerror());
  auto count = reinterpret_cast<GetCount>(dlsym(lib, "OfxGetNumberOfPlugins"));
  auto get = reinterpret_cast<GetPlugin>(dlsym(lib, "OfxGetPlugin"));
  if (!count || !get || count() < 1 || !(*plugin = get(0))) {
    dlclose(lib);
    throw std::runtime_error(path + ": no OfxGetNumberOfPlugins/OfxGetPlugin or no plug-in");
  }
  return lib;
}

void describe_host(PropertySet& p) {
  p.set_string(kOfxPropName, "org.rivulet.TestHost");
  p.set_string(kOfxPropLabel, "rivulet test host");
  p.set_int(kOfxPropAPIVersion, 1, 0);
  p.set_int(kOfxPropAPIVersion, 4, 1);
  p.set_int(kOfxImageEffectHostPropIsBackground, 1);
  p.set_int(kOfxImageEffectPropSupportsMultiResolution, 1);
  p.set_int(kOfxImageEffectPropSupportsTiles, 1);
  p.set_int(kOfxImageEffectPropTemporalClipAccess, 0);
  p.set_int(kOfxImageEffectPropSupportsMultipleClipDepths, 0);
  p.set_int(kOfxImageEffectPropSupportsMultipleClipPARs, 0);
  p.set_string(kOfxImageEffectPropSupportedComponents, kOfxImageComponentRGBA, 0);
  p.set_string(kOfxImageEffectPropSupportedComponents, kOfxImageComponentAlpha, 1);
  p.set_string(kOfxImageEffectPropSupportedContexts, kOfxImageEffectContextFilter, 0);
  p.set_string(kOfxImageEffectPropSupportedContexts, kOfxImageEffectContextGeneral, 1);
}

}  // namespace

Host::Host(const std::string& bundle_binary) : state_(std::make_unique<State>()) {
  library_ = open_bundle(bundle_binary, &plugin_);
  g_state = state_.get();
  describe_host(state_->host_props);
  state_->host.host = &state_->host_props;
  state_->host.fetchSuite = fetch_suite;
  plugin_->setHost(&state_->host);
  if (OfxStatus s = action(kOfxActionLoad, nullptr, nullptr, nullptr)) {
    dlclose(library_);
    throw std::runtime_error("the load action failed with status " + std::to_string(s));
  }
  state_->descriptor = std::make_unique<OfxImageEffectStruct>();
  state_->descriptor->props.set_string(kOfxPropType, kOfxTypeImageEffect);
  if (OfxStatus s = action(kOfxActionDescribe, state_->descriptor.get(), nullptr, nullptr)) {
    throw std::runtime_error("the describe action failed with status " + std::to_string(s));
  }
}

PropertySet& Host::descriptor_props() {
  return state_->descriptor->props;
}

Host::~Host() {
  action(kOfxActionUnload, nullptr, nullptr, nullptr);
  dlclose(library_);
  g_state = nullptr;
}

OfxStatus Host::action(const char* name, const void* handle, PropertySet* in, PropertySet* out) {
  return plugin_->mainEntry(name, handle, in, out);
}

std::vector<std::string> Host::messages() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->messages;
}

OfxStatus load_without_suites(const std::string& bundle_binary) {
  OfxPlugin* plugin = nullptr;
  void* lib = open_bundle(bundle_binary, &plugin);
  Host::State state;
  state.offer_suites = false;
  g_state = &state;
  state.host.host = &state.host_props;
  state.host.fetchSuite = fetch_suite;
  plugin->setHost(&state.host);
  const OfxStatus s = plugin->mainEntry(kOfxActionLoad, nullptr, nullptr, nullptr);
  plugin->mainEntry(kOfxActionUnload, nullptr, nullptr, nullptr);
  g_state = nullptr;
  dlclose(lib);
  return s;
}

}  // namespace rivulet::ofx::testing

namespace rivulet::ofx::testing {
namespace {

void copy_props(PropertySet& to, PropertySet& from) {
  std::lock_guard<std::mutex> lock(from.mutex);
  to.props = from.props;
}

// The instance's parameter: the descriptor's properties, its value the default.
std::unique_ptr<OfxParamStruct> instance_param(OfxParamStruct& d) {
  auto p = std::make_unique<OfxParamStruct>();
  p->type = d.type;
  p->name = d.name;
  copy_props(p->props, d.props);
  if (p->props.dimension(kOfxParamPropDefault) > 0) {
    if (d.type == kOfxParamTypeDouble || d.type == kOfxParamTypeRGB) {
      for (int k = 0; k < p->props.dimension(kOfxParamPropDefault); ++k) {
        p->d[static_cast<std::size_t>(k)] = p->props.get_double(kOfxParamPropDefault, k);
      }
    } else if (d.type == kOfxParamTypeString) {
      p->s = p->props.get_string(kOfxParamPropDefault);
    } else {
      p->i = p->props.get_int(kOfxParamPropDefault);
    }
  }
  return p;
}

}  // namespace

std::unique_ptr<Instance> Host::create(const std::string& context) {
  auto& described = state_->contexts[context];
  if (!described) {
    described = std::make_unique<OfxImageEffectStruct>();
    copy_props(described->props, state_->descriptor->props);
    PropertySet in;
    in.set_string(kOfxImageEffectPropContext, context);
    if (OfxStatus s =
            action(kOfxImageEffectActionDescribeInContext, described.get(), &in, nullptr)) {
      described.reset();
      throw std::runtime_error("describe in context " + context + " failed with status " +
                               std::to_string(s));
    }
  }
  return std::unique_ptr<Instance>(new Instance(*this, context));
}

Instance::Instance(Host& host, const std::string& context)
    : effect_(std::make_unique<Effect>()), host_(host), context_(context) {
  OfxImageEffectStruct& d = *host.state_->contexts.at(context);
  auto* e = new OfxImageEffectStruct;
  effect_->handle = e;
  copy_props(e->props, d.props);
  e->props.set_string(kOfxPropType, kOfxTypeImageEffectInstance);
  e->props.set_string(kOfxImageEffectPropContext, context);
  e->props.set_pointer(kOfxPropInstanceData, nullptr);
  e->props.set_int(kOfxPropIsInteractive, 0);
  for (const std::string& name : d.params.order) {
    e->params.order.push_back(name);
    e->params.params[name] = instance_param(*d.params.params.at(name));
  }
  for (auto& [name, clip] : d.clips) {
    auto c = std::make_unique<OfxImageClipStruct>();
    c->name = name;
    copy_props(c->props, clip->props);
    c->props.set_int(kOfxImageClipPropConnected, name == kOfxImageEffectOutputClipName);
    c->props.set_string(kOfxImageEffectPropPixelDepth, kOfxBitDepthFloat);
    c->props.set_string(kOfxImageEffectPropComponents, kOfxImageComponentRGBA);
    c->props.set_string(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
    c->props.set_double(kOfxImagePropPixelAspectRatio, 1.0);
    {
      std::lock_guard<std::mutex> lock(g_owner_mutex);
      g_owners[c.get()] = e;
    }
    e->clips[name] = std::move(c);
  }
  if (OfxStatus s = host_.action(kOfxActionCreateInstance, e, nullptr, nullptr)) {
    throw std::runtime_error("create instance failed with status " + std::to_string(s));
  }
}

Instance::~Instance() {
  OfxImageEffectStruct* e = effect_->handle;
  host_.action(kOfxActionDestroyInstance, e, nullptr, nullptr);
  {
    std::lock_guard<std::mutex> lock(g_owner_mutex);
    for (auto& [name, clip] : e->clips) g_owners.erase(clip.get());
  }
  delete e;
}

void Instance::instance_changed(const std::string& param) {
  PropertySet in;
  in.set_string(kOfxPropType, kOfxTypeParameter);
  in.set_string(kOfxPropName, param);
  in.set_string(kOfxPropChangeReason, kOfxChangeUserEdited);
  in.set_double(kOfxPropTime, 1.0);
  in.set_double(kOfxImageEffectPropRenderScale, 1.0, 0);
  in.set_double(kOfxImageEffectPropRenderScale, 1.0, 1);
  OfxImageEffectStruct* e = effect_->handle;
  host_.action(kOfxActionBeginInstanceChanged, e, &in, nullptr);
  host_.action(kOfxActionInstanceChanged, e, &in, nullptr);
  host_.action(kOfxActionEndInstanceChanged, e, &in, nullptr);
}

void Instance::set(const std::string& param, double value) {
  effect_->handle->params.params.at(param)->d[0] = value;
  instance_changed(param);
}
void Instance::set(const std::string& param, int value) {
  effect_->handle->params.params.at(param)->i = value;
  instance_changed(param);
}
void Instance::set(const std::string& param, const std::string& value) {
  effect_->handle->params.params.at(param)->s = value;
  instance_changed(param);
}
void Instance::set_rgb(const std::string& param, double r, double g, double b) {
  effect_->handle->params.params.at(param)->d = {r, g, b};
  instance_changed(param);
}

void Instance::set_source(const HostBuffer& image, std::optional<OfxRectD> rod) {
  OfxImageClipStruct& c = *effect_->handle->clips.at(kOfxImageEffectSimpleSourceClipName);
  c.image = image;
  c.rod = rod;
  c.props.set_int(kOfxImageClipPropConnected, 1);
  for (auto& [name, clip] : effect_->handle->clips) {
    clip->props.set_string(kOfxImageEffectPropPixelDepth, image.depth);
  }
}

void Instance::set_holdout(const HostBuffer& image) {
  OfxImageClipStruct& c = *effect_->handle->clips.at("Holdout");
  c.image = image;
  c.props.set_int(kOfxImageClipPropConnected, 1);
  c.props.set_string(kOfxImageEffectPropComponents,
                     image.components == 1 ? kOfxImageComponentAlpha : kOfxImageComponentRGBA);
}

int Instance::live_images() {
  std::lock_guard<std::mutex> lock(effect_->handle->mutex);
  return effect_->handle->live_images;
}

namespace {

void set_scale(PropertySet& p, double scale) {
  p.set_double(kOfxImageEffectPropRenderScale, scale, 0);
  p.set_double(kOfxImageEffectPropRenderScale, scale, 1);
}

void set_rect(PropertySet& p, const char* name, const OfxRectD& r) {
  const double v[4] = {r.x1, r.y1, r.x2, r.y2};
  for (int k = 0; k < 4; ++k) p.set_double(name, v[k], k);
}

OfxRectD get_rect(PropertySet& p, const std::string& name) {
  return {p.get_double(name, 0), p.get_double(name, 1), p.get_double(name, 2),
          p.get_double(name, 3)};
}

}  // namespace

OfxRectD Instance::source_roi(double time, const OfxRectD& window) {
  PropertySet in, out;
  in.set_double(kOfxPropTime, time);
  set_scale(in, 1.0);
  set_rect(in, kOfxImageEffectPropRegionOfInterest, window);
  const std::string name =
      std::string("OfxImageClipPropRoI_") + kOfxImageEffectSimpleSourceClipName;
  set_rect(out, name.c_str(), window);  // the default the specification asks the host to set
  host_.action(kOfxImageEffectActionGetRegionsOfInterest, effect_->handle, &in, &out);
  return get_rect(out, name);
}

std::pair<OfxStatus, std::string> Instance::is_identity(double time, double scale) {
  OfxImageEffectStruct* e = effect_->handle;
  OfxRectD rod{0, 0, 0, 0};
  clip_get_rod(e->clips.at(kOfxImageEffectSimpleSourceClipName).get(), time, &rod);
  PropertySet in, out;
  in.set_double(kOfxPropTime, time);
  in.set_string(kOfxImageEffectPropFieldToRender, kOfxImageFieldNone);
  set_scale(in, scale);
  const int window[4] = {0, 0, static_cast<int>(std::lround(rod.x2 * scale)),
                         static_cast<int>(std::lround(rod.y2 * scale))};
  for (int k = 0; k < 4; ++k) in.set_int(kOfxImageEffectPropRenderWindow, window[k], k);
  out.set_string(kOfxPropName, "");
  out.set_double(kOfxPropTime, time);
  const OfxStatus s = host_.action(kOfxImageEffectActionIsIdentity, e, &in, &out);
  return {s, s == kOfxStatOK ? out.get_string(kOfxPropName) : ""};
}

Instance::Render Instance::render(double time, double scale, OfxRectI window) {
  OfxImageEffectStruct* e = effect_->handle;
  OfxImageClipStruct& source = *e->clips.at(kOfxImageEffectSimpleSourceClipName);
  Render r;
  // Clip preferences: the host's defaults, then the plug-in's answers.
  PropertySet prefs;
  prefs.set_string(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
  prefs.set_int(kOfxImageEffectFrameVarying, 0);
  host_.action(kOfxImageEffectActionGetClipPreferences, e, nullptr, &prefs);
  e->clips.at(kOfxImageEffectOutputClipName)
      ->props.set_string(kOfxImageEffectPropPreMultiplication,
                         prefs.get_string(kOfxImageEffectPropPreMultiplication));
  // Region of definition, at the render scale.
  OfxRectD rod{0, 0, 0, 0};
  clip_get_rod(&source, time, &rod);
  PropertySet rod_in, rod_out;
  rod_in.set_double(kOfxPropTime, time);
  set_scale(rod_in, scale);
  set_rect(rod_out, kOfxImageEffectPropRegionOfDefinition, rod);
  host_.action(kOfxImageEffectActionGetRegionOfDefinition, e, &rod_in, &rod_out);
  rod = get_rect(rod_out, kOfxImageEffectPropRegionOfDefinition);
  if (window.x2 <= window.x1 || window.y2 <= window.y1) {
    window = {
        static_cast<int>(std::floor(rod.x1 * scale)), static_cast<int>(std::floor(rod.y1 * scale)),
        static_cast<int>(std::ceil(rod.x2 * scale)), static_cast<int>(std::ceil(rod.y2 * scale))};
  }
  source_roi(time, {window.x1 / scale, window.y1 / scale, window.x2 / scale, window.y2 / scale});
  const auto identity = is_identity(time, scale);
  r.output = HostBuffer::make(window, source.image ? source.image->depth : kOfxBitDepthFloat, 4);
  if (identity.first == kOfxStatOK) {  // the host copies the clip it is told
    const HostBuffer& src = *e->clips.at(identity.second)->image;
    for (int y = window.y1; y < window.y2; ++y) {
      for (int x = window.x1; x < window.x2; ++x) {
        const bool inside =
            x >= src.bounds.x1 && x < src.bounds.x2 && y >= src.bounds.y1 && y < src.bounds.y2;
        for (int k = 0; k < 4; ++k) r.output.set(x, y, k, inside ? src.at(x, y, k) : 0.0f);
      }
    }
  } else {
    PropertySet seq;
    seq.set_double(kOfxImageEffectPropFrameRange, time, 0);
    seq.set_double(kOfxImageEffectPropFrameRange, time, 1);
    seq.set_double("OfxImageEffectPropFrameStep", 1.0);
    seq.set_int(kOfxPropIsInteractive, 0);
    set_scale(seq, scale);
    host_.action(kOfxImageEffectActionBeginSequenceRender, e, &seq, nullptr);
    PropertySet in;
    in.set_double(kOfxPropTime, time);
    in.set_string(kOfxImageEffectPropFieldToRender, kOfxImageFieldNone);
    set_scale(in, scale);
    const int w[4] = {window.x1, window.y1, window.x2, window.y2};
    for (int k = 0; k < 4; ++k) in.set_int(kOfxImageEffectPropRenderWindow, w[k], k);
    in.set_int(kOfxImageEffectPropSequentialRenderStatus, 0);
    in.set_int(kOfxPropIsInteractive, 0);
    t_output = &r.output;
    r.status = host_.action(kOfxImageEffectActionRender, e, &in, nullptr);
    t_output = nullptr;
    host_.action(kOfxImageEffectActionEndSequenceRender, e, &seq, nullptr);
  }
  std::lock_guard<std::mutex> lock(e->mutex);
  r.persistent_message = e->persistent_message;
  return r;
}

}  // namespace rivulet::ofx::testing
