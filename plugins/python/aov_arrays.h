/// @file aov_arrays.h
/// @brief AOV planes (field/aov_frame.h) as numpy arrays: one float32 array of shape
/// (height, width) per channel, row 0 at the top of the pane, keyed by the Nuke channel name.
#pragma once

#include <pybind11/pybind11.h>

#include "rivulet/field/aov_frame.h"

namespace rivulet::python {

/// {"mask.Y": array, ...} for every non-empty plane of `frame` (copies).
pybind11::dict aov_planes_to_dict(const field::AovFrame& frame);

}  // namespace rivulet::python
