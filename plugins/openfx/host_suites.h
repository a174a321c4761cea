/// @file host_suites.h
/// @brief The host's suites as the plug-in fetched them at load (OpenFX 1.4, "The Plug-in Main
/// Entry Point" and "Suites"), and small typed wrappers over the property suite that turn a
/// failed call into an exception (caught at the C boundary in plugin_entry.cpp).
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "ofx_api.h"

namespace rivulet::ofx {

struct HostSuites {
  OfxHost* host = nullptr;
  const OfxPropertySuiteV1* property = nullptr;
  const OfxImageEffectSuiteV1* effect = nullptr;
  const OfxParameterSuiteV1* param = nullptr;
  const OfxMemorySuiteV1* memory = nullptr;
  const OfxMultiThreadSuiteV1* thread = nullptr;
  const OfxMessageSuiteV2* message = nullptr;
};

/// The suites of the current host (set by setHost and the load action).
HostSuites& suites();

/// Fetches every suite the plug-in needs; false (and nothing kept) when the host lacks one, with
/// the name of the first missing suite in `missing`.
bool fetch_suites(OfxHost* host, std::string& missing);

/// A host call that did not return kOfxStatOK.
class OfxCallError : public std::runtime_error {
 public:
  OfxCallError(const std::string& what, OfxStatus status)
      : std::runtime_error(what), status_(status) {}
  OfxStatus status() const { return status_; }

 private:
  OfxStatus status_;
};

/// Throws OfxCallError naming `what` unless `status` is kOfxStatOK.
void check(OfxStatus status, const char* what);

/// Typed access to one property set.
class Props {
 public:
  explicit Props(OfxPropertySetHandle handle) : h_(handle) {}
  OfxPropertySetHandle handle() const { return h_; }

  void set(const char* name, const std::string& value, int index = 0) const;
  void set(const char* name, const char* value, int index = 0) const;
  void set(const char* name, int value, int index = 0) const;
  void set(const char* name, double value, int index = 0) const;
  void set(const char* name, void* value, int index = 0) const;
  void set_doubles(const char* name, const double* values, int count) const;

  std::string get_string(const char* name, int index = 0) const;
  int get_int(const char* name, int index = 0) const;
  double get_double(const char* name, int index = 0) const;
  void* get_pointer(const char* name, int index = 0) const;
  void get_doubles(const char* name, double* values, int count) const;
  void get_ints(const char* name, int* values, int count) const;
  /// The value or `fallback` when the host does not have the property.
  std::string string_or(const char* name, const std::string& fallback) const;
  int int_or(const char* name, int fallback) const;

 private:
  OfxPropertySetHandle h_;
};

/// The effect's own property set.
Props effect_props(OfxImageEffectHandle effect);

}  // namespace rivulet::ofx
