// A small OpenFX 1.4 host of the project's own, for the plug-in's tests: it dlopens a bundle,
// offers the property, image effect, parameter, memory, multithread and message (V2) suites,
// and runs the action sequence a compositing host runs (load, describe, describe in context,
// create instance, instance changed, clip preferences, region of definition, regions of
// interest, is identity, begin / render / end sequence, destroy, unload) on in-memory clips.
// Images are float, 16-bit or 8-bit RGBA, bottom-up, in host pixel coordinates.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ofx_api.h"

/// A property set: named, typed, multi-dimensional values (the host side of the property suite).
struct OfxPropertySetStruct {
  struct Prop {
    char type = 0;  ///< 's', 'd', 'i', 'p'
    std::vector<std::string> s;
    std::vector<double> d;
    std::vector<int> i;
    std::vector<void*> p;
    int size() const;
  };
  std::map<std::string, Prop> props;
  std::mutex mutex;  // renders of two threads read the same sets

  void set_string(const std::string& name, const std::string& v, int index = 0);
  void set_double(const std::string& name, double v, int index = 0);
  void set_int(const std::string& name, int v, int index = 0);
  void set_pointer(const std::string& name, void* v, int index = 0);
  std::string get_string(const std::string& name, int index = 0);
  int get_int(const std::string& name, int index = 0);
  double get_double(const std::string& name, int index = 0);
  int dimension(const std::string& name);
};

namespace rivulet::ofx::testing {

using PropertySet = OfxPropertySetStruct;

/// The host's property suite over OfxPropertySetStruct (ofx_test_properties.cpp).
const OfxPropertySuiteV1& property_suite();

/// An image in host memory: `components` floats (or shorts, bytes) per pixel, rows bottom-up
/// from bounds.y1.
struct HostBuffer {
  OfxRectI bounds{0, 0, 0, 0};
  std::string depth = kOfxBitDepthFloat;
  int components = 4;
  std::vector<unsigned char> bytes;
  int row_bytes() const;
  int bytes_per_sample() const;
  /// Sample k of pixel (x, y) as a float in 0..1 (integer depths) or as stored.
  float at(int x, int y, int k) const;
  void set(int x, int y, int k, float v);
  static HostBuffer make(const OfxRectI& bounds, const std::string& depth, int components);
};

/// A float RGBA image with rows top-down, as files and rivulet's plates hold them.
struct TopDownImage {
  int width = 0, height = 0;
  std::vector<float> rgba;
  float* px(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  const float* px(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

/// The image as a host buffer over (0,0)-(width,height), at `depth`.
HostBuffer to_host(const TopDownImage& image, const std::string& depth = kOfxBitDepthFloat);
/// A host buffer as a top-down float image of its bounds.
TopDownImage to_top_down(const HostBuffer& buffer);

class Host;

/// One instance of the effect, with its clips and parameters.
class Instance {
 public:
  ~Instance();
  /// Sets a parameter's value (double, int, string; three doubles for RGB).
  void set(const std::string& param, double value);
  void set(const std::string& param, int value);
  void set(const std::string& param, const std::string& value);
  void set_rgb(const std::string& param, double r, double g, double b);
  /// The plate of the Source clip for every time, and the optional Holdout matte.
  /// `rod`: the clip's region of definition in canonical coordinates (default: the image's
  /// bounds), larger than the image for a proxy render's Source.
  void set_source(const HostBuffer& image, std::optional<OfxRectD> rod = std::nullopt);
  void set_holdout(const HostBuffer& image);
  /// Images fetched by the plug-in and not yet released.
  int live_images();

  struct Render {
    OfxStatus status = kOfxStatOK;
    HostBuffer output;               ///< over the render window
    std::string persistent_message;  ///< after the render ("" when cleared)
  };
  /// Runs clip preferences, region of definition, regions of interest, is identity and
  /// begin / render / end for one frame at `scale`, over `window` (the whole frame when empty).
  Render render(double time, double scale = 1.0, OfxRectI window = {0, 0, 0, 0});
  /// The is-identity action's answer at `time`: status, and the clip named when kOfxStatOK.
  std::pair<OfxStatus, std::string> is_identity(double time, double scale = 1.0);
  /// The Source clip's region of interest the effect asks for to render `window` (canonical).
  OfxRectD source_roi(double time, const OfxRectD& window);
  std::string context() const { return context_; }

  struct Effect;
  std::unique_ptr<Effect> effect_;

 private:
  friend class Host;
  Instance(Host& host, const std::string& context);
  void instance_changed(const std::string& param);
  Host& host_;
  std::string context_;
};

/// The host: loads the bundle, describes the plug-in and makes instances.
class Host {
 public:
  /// dlopens `bundle_binary`, sets the host, loads and describes plug-in 0. Throws
  /// std::runtime_error naming what failed.
  explicit Host(const std::string& bundle_binary);
  ~Host();
  Host(const Host&) = delete;
  Host& operator=(const Host&) = delete;

  /// Describes the context and creates an instance in it.
  std::unique_ptr<Instance> create(const std::string& context);
  /// Runs an action on the plug-in.
  OfxStatus action(const char* name, const void* handle, PropertySet* in, PropertySet* out);

  const OfxPlugin& plugin() const { return *plugin_; }
  PropertySet& descriptor_props();
  /// Messages the plug-in posted with message() (not persistent ones), oldest first.
  std::vector<std::string> messages();

  struct State;
  std::unique_ptr<State> state_;

 private:
  void* library_ = nullptr;
  OfxPlugin* plugin_ = nullptr;
};

/// Loads `bundle_binary` in a host that offers no suites at all and returns the load action's
/// status.
OfxStatus load_without_suites(const std::string& bundle_binary);

}  // namespace rivulet::ofx::testing
