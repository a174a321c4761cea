/// @file comp_plan.h
/// @brief What the plan of a comp job (plan_comp_job, comp_job.h: every check before the first
/// frame) and the rendering of its frames share: the AOV frames each frame reads for its trails,
/// and whether the job writes data layers.
#pragma once

#include <vector>

#include "rivulet/comp/comp_job.h"

namespace rivulet::comp {

/// The frames of history before `frame` that trails need (those on disk: `aov_frames`, sorted),
/// oldest first, then `frame`.
std::vector<int> trail_frames(int frame, const TrailOptions& trails,
                              const std::vector<int>& aov_frames);

/// Whether the job writes layers that are data (coordinates, vectors, ids), which a lossy
/// compression would change.
bool writes_data_layers(const CompJob& job);

}  // namespace rivulet::comp
