// The host's suites and typed property access. See host_suites.h.
#include "host_suites.h"

#include <fmt/format.h>

namespace rivulet::ofx {

HostSuites& suites() {
  static HostSuites s;
  return s;
}

bool fetch_suites(OfxHost* host, std::string& missing) {
  HostSuites s;
  s.host = host;
  auto fetch = [&](const char* name, int version) -> const void* {
    const void* suite =
        host && host->fetchSuite ? host->fetchSuite(host->host, name, version) : nullptr;
    if (!suite && missing.empty()) missing = fmt::format("{} V{}", name, version);
    return suite;
  };
  s.property = static_cast<const OfxPropertySuiteV1*>(fetch(kOfxPropertySuite, 1));
  s.effect = static_cast<const OfxImageEffectSuiteV1*>(fetch(kOfxImageEffectSuite, 1));
  s.param = static_cast<const OfxParameterSuiteV1*>(fetch(kOfxParameterSuite, 1));
  s.memory = static_cast<const OfxMemorySuiteV1*>(fetch(kOfxMemorySuite, 1));
  s.thread = static_cast<const OfxMultiThreadSuiteV1*>(fetch(kOfxMultiThreadSuite, 1));
  s.message = static_cast<const OfxMessageSuiteV2*>(fetch(kOfxMessageSuite, 2));
  if (!missing.empty()) {
    suites() = HostSuites{};  // a host that refused is not used by any later action
    return false;
  }
  suites() = s;
  return true;
}

void check(OfxStatus status, const char* what) {
  if (status != kOfxStatOK) {
    throw OfxCallError(fmt::format("host call {} failed with status {}", what, status), status);
  }
}

namespace {
const OfxPropertySuiteV1& ps() {
  return *suites().property;
}
}  // namespace

void Props::set(const char* name, const std::string& value, int index) const {
  set(name, value.c_str(), index);
}
void Props::set(const char* name, const char* value, int index) const {
  check(ps().propSetString(h_, name, index, value), name);
}
void Props::set(const char* name, int value, int index) const {
  check(ps().propSetInt(h_, name, index, value), name);
}
void Props::set(const char* name, double value, int index) const {
  check(ps().propSetDouble(h_, name, index, value), name);
}
void Props::set(const char* name, void* value, int index) const {
  check(ps().propSetPointer(h_, name, index, value), name);
}
void Props::set_doubles(const char* name, const double* values, int count) const {
  check(ps().propSetDoubleN(h_, name, count, values), name);
}

std::string Props::get_string(const char* name, int index) const {
  char* value = nullptr;
  check(ps().propGetString(h_, name, index, &value), name);
  return value ? value : "";
}
int Props::get_int(const char* name, int index) const {
  int value = 0;
  check(ps().propGetInt(h_, name, index, &value), name);
  return value;
}
double Props::get_double(const char* name, int index) const {
  double value = 0;
  check(ps().propGetDouble(h_, name, index, &value), name);
  return value;
}
void* Props::get_pointer(const char* name, int index) const {
  void* value = nullptr;
  check(ps().propGetPointer(h_, name, index, &value), name);
  return value;
}
void Props::get_doubles(const char* name, double* values, int count) const {
  check(ps().propGetDoubleN(h_, name, count, values), name);
}
void Props::get_ints(const char* name, int* values, int count) const {
  check(ps().propGetIntN(h_, name, count, values), name);
}
std::string Props::string_or(const char* name, const std::string& fallback) const {
  char* value = nullptr;
  return ps().propGetString(h_, name, 0, &value) == kOfxStatOK && value ? value : fallback;
}
int Props::int_or(const char* name, int fallback) const {
  int value = 0;
  return ps().propGetInt(h_, name, 0, &value) == kOfxStatOK ? value : fallback;
}

Props effect_props(OfxImageEffectHandle effect) {
  OfxPropertySetHandle h = nullptr;
  check(suites().effect->getPropertySet(effect, &h), "getPropertySet");
  return Props(h);
}

}  // namespace rivulet::ofx
