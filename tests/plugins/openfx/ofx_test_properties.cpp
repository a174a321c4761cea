// The test host's property sets and property suite (OpenFX 1.4 "Properties"). See
// ofx_test_host.h.
#include <mutex>
#include <string>
#include <vector>

#include "ofx_test_host.h"

using rivulet::ofx::testing::PropertySet;

// --- Property sets ------------------------------------------------------------------------

int OfxPropertySetStruct::Prop::size() const {
  switch (type) {
    case 's':
      return static_cast<int>(s.size());
    case 'd':
      return static_cast<int>(d.size());
    case 'i':
      return static_cast<int>(i.size());
    default:
      return static_cast<int>(p.size());
  }
}

namespace {

template <class T>
void put(std::vector<T>& v, int index, const T& value) {
  if (static_cast<int>(v.size()) <= index) v.resize(static_cast<std::size_t>(index) + 1);
  v[static_cast<std::size_t>(index)] = value;
}

}  // namespace

void OfxPropertySetStruct::set_string(const std::string& name, const std::string& v, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  Prop& p = props[name];
  p.type = 's';
  put(p.s, index, v);
}
void OfxPropertySetStruct::set_double(const std::string& name, double v, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  Prop& p = props[name];
  p.type = 'd';
  put(p.d, index, v);
}
void OfxPropertySetStruct::set_int(const std::string& name, int v, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  Prop& p = props[name];
  p.type = 'i';
  put(p.i, index, v);
}
void OfxPropertySetStruct::set_pointer(const std::string& name, void* v, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  Prop& p = props[name];
  p.type = 'p';
  put(p.p, index, v);
}
std::string OfxPropertySetStruct::get_string(const std::string& name, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  auto it = props.find(name);
  if (it == props.end() || index >= it->second.size()) return "";
  return it->second.s[static_cast<std::size_t>(index)];
}
int OfxPropertySetStruct::get_int(const std::string& name, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  auto it = props.find(name);
  if (it == props.end() || index >= it->second.size() || it->second.type != 'i') return 0;
  return it->second.i[static_cast<std::size_t>(index)];
}
double OfxPropertySetStruct::get_double(const std::string& name, int index) {
  std::lock_guard<std::mutex> lock(mutex);
  auto it = props.find(name);
  if (it == props.end() || index >= it->second.size() || it->second.type != 'd') return 0;
  return it->second.d[static_cast<std::size_t>(index)];
}
int OfxPropertySetStruct::dimension(const std::string& name) {
  std::lock_guard<std::mutex> lock(mutex);
  auto it = props.find(name);
  return it == props.end() ? 0 : it->second.size();
}

namespace {

// The property suite over OfxPropertySetStruct. Setting a property of another type than it
// has, or getting a missing one, fails as a host does.
template <class T>
OfxStatus set_value(OfxPropertySetHandle h, const char* name, int index, char type,
                    std::vector<T> OfxPropertySetStruct::Prop::*field, T value) {
  if (!h || !name || index < 0) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(h->mutex);
  auto& prop = h->props[name];
  if (prop.type && prop.type != type) return kOfxStatErrValue;
  prop.type = type;
  put(prop.*field, index, value);
  return kOfxStatOK;
}

template <class T>
OfxStatus get_value(OfxPropertySetHandle h, const char* name, int index, char type,
                    std::vector<T> OfxPropertySetStruct::Prop::*field, T* value) {
  if (!h || !name || !value) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(h->mutex);
  auto it = h->props.find(name);
  if (it == h->props.end()) return kOfxStatErrUnknown;
  if (it->second.type != type) return kOfxStatErrValue;
  const auto& v = it->second.*field;
  if (index < 0 || index >= static_cast<int>(v.size())) return kOfxStatErrBadIndex;
  *value = v[static_cast<std::size_t>(index)];
  return kOfxStatOK;
}

OfxStatus prop_set_pointer(OfxPropertySetHandle h, const char* n, int i, void* v) {
  return set_value<void*>(h, n, i, 'p', &OfxPropertySetStruct::Prop::p, v);
}
OfxStatus prop_set_string(OfxPropertySetHandle h, const char* n, int i, const char* v) {
  return set_value<std::string>(h, n, i, 's', &OfxPropertySetStruct::Prop::s, v ? v : "");
}
OfxStatus prop_set_double(OfxPropertySetHandle h, const char* n, int i, double v) {
  return set_value<double>(h, n, i, 'd', &OfxPropertySetStruct::Prop::d, v);
}
OfxStatus prop_set_int(OfxPropertySetHandle h, const char* n, int i, int v) {
  return set_value<int>(h, n, i, 'i', &OfxPropertySetStruct::Prop::i, v);
}
OfxStatus prop_set_pointer_n(OfxPropertySetHandle h, const char* n, int c, void* const* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_set_pointer(h, n, i, v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_set_string_n(OfxPropertySetHandle h, const char* n, int c, const char* const* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_set_string(h, n, i, v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_set_double_n(OfxPropertySetHandle h, const char* n, int c, const double* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_set_double(h, n, i, v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_set_int_n(OfxPropertySetHandle h, const char* n, int c, const int* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_set_int(h, n, i, v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_get_pointer(OfxPropertySetHandle h, const char* n, int i, void** v) {
  return get_value<void*>(h, n, i, 'p', &OfxPropertySetStruct::Prop::p, v);
}
OfxStatus prop_get_string(OfxPropertySetHandle h, const char* n, int i, char** v) {
  if (!h || !n || !v) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(h->mutex);
  auto it = h->props.find(n);
  if (it == h->props.end()) return kOfxStatErrUnknown;
  if (it->second.type != 's') return kOfxStatErrValue;
  if (i < 0 || i >= static_cast<int>(it->second.s.size())) return kOfxStatErrBadIndex;
  *v = const_cast<char*>(it->second.s[static_cast<std::size_t>(i)].c_str());
  return kOfxStatOK;
}
OfxStatus prop_get_double(OfxPropertySetHandle h, const char* n, int i, double* v) {
  return get_value<double>(h, n, i, 'd', &OfxPropertySetStruct::Prop::d, v);
}
OfxStatus prop_get_int(OfxPropertySetHandle h, const char* n, int i, int* v) {
  return get_value<int>(h, n, i, 'i', &OfxPropertySetStruct::Prop::i, v);
}
OfxStatus prop_get_pointer_n(OfxPropertySetHandle h, const char* n, int c, void** v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_get_pointer(h, n, i, &v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_get_string_n(OfxPropertySetHandle h, const char* n, int c, char** v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_get_string(h, n, i, &v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_get_double_n(OfxPropertySetHandle h, const char* n, int c, double* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_get_double(h, n, i, &v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_get_int_n(OfxPropertySetHandle h, const char* n, int c, int* v) {
  for (int i = 0; i < c; ++i) {
    if (OfxStatus s = prop_get_int(h, n, i, &v[i])) return s;
  }
  return kOfxStatOK;
}
OfxStatus prop_reset(OfxPropertySetHandle, const char*) {
  return kOfxStatOK;
}
OfxStatus prop_get_dimension(OfxPropertySetHandle h, const char* n, int* count) {
  if (!h || !n || !count) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(h->mutex);
  auto it = h->props.find(n);
  if (it == h->props.end()) return kOfxStatErrUnknown;
  *count = it->second.size();
  return kOfxStatOK;
}

const OfxPropertySuiteV1 kPropertySuite = {
    prop_set_pointer,  prop_set_string,   prop_set_double,    prop_set_int,      prop_set_pointer_n,
    prop_set_string_n, prop_set_double_n, prop_set_int_n,     prop_get_pointer,  prop_get_string,
    prop_get_double,   prop_get_int,      prop_get_pointer_n, prop_get_string_n, prop_get_double_n,
    prop_get_int_n,    prop_reset,        prop_get_dimension};

}  // namespace

namespace rivulet::ofx::testing {
const OfxPropertySuiteV1& property_suite() {
  return kPropertySuite;
}
}  // namespace rivulet::ofx::testing
