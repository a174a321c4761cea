// Library versions for `rivulet --version`: read from each library at run time where it has a
// call for it (OCIO, OIIO, Embree's device property), else from its version header.
#include "cli/library_versions.h"

#include <OpenColorIO/OpenColorIO.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <OpenImageIO/imageio.h>
#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <oneapi/tbb/version.h>
#include <openvdb/version.h>

namespace rivulet::cli {

namespace {
std::string embree_version() {
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) return RTC_VERSION_STRING;
  const long v = static_cast<long>(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION));
  rtcReleaseDevice(device);
  return fmt::format("{}.{}.{}", v / 10000, (v / 100) % 100, v % 100);
}
}  // namespace

std::vector<std::pair<std::string, std::string>> library_versions() {
  const int oiio = OIIO::openimageio_version();  // 20407 -> 2.4.7
  return {
      {"OpenVDB", openvdb::getLibraryVersionString()},
      {"OpenEXR", OPENEXR_VERSION_STRING},
      {"OpenColorIO", OCIO_NAMESPACE::GetVersion()},
      {"OpenImageIO", fmt::format("{}.{}.{}", oiio / 10000, (oiio / 100) % 100, oiio % 100)},
      {"Embree", embree_version()},
      {"TBB", TBB_runtime_version()},
  };
}

}  // namespace rivulet::cli
