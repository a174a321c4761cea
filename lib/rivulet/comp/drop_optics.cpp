// The one place the analytic modes are made. See drop_optics.h.
#include "rivulet/comp/drop_optics.h"

#include <fmt/format.h>

#include "rivulet/comp/distort_optics.h"
#include "rivulet/comp/refract_optics.h"
#include "rivulet/core/error.h"

namespace rivulet::comp {

CompMode parse_comp_mode(const std::string& text) {
  if (text == "distort") return CompMode::distort;
  if (text == "refract") return CompMode::refract;
  if (text == "raytrace") return CompMode::raytrace;
  throw ValueError(fmt::format("--mode '{}' is not one of: distort, refract, raytrace", text));
}

std::unique_ptr<DropOptics> make_drop_optics(CompMode mode, const OpticsContext& context) {
  switch (mode) {
    case CompMode::distort:
      return std::make_unique<DistortOptics>(context);
    case CompMode::refract:
      return std::make_unique<RefractOptics>(context);
    case CompMode::raytrace:
      break;
  }
  throw ValueError("--mode raytrace needs the VDB level set (make_raytrace_optics)");
}

}  // namespace rivulet::comp
