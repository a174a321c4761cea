// The plan of `rivulet comp` (DESIGN.md "Compositing", "Errors and bad input"): every check
// before the first frame is rendered (options, frame ranges, missing frames, outputs). See
// comp_job.h and comp_plan.h.
#include "rivulet/comp/comp_plan.h"

#include <algorithm>
#include <filesystem>
#include <memory>

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/output_check.h"
#include "rivulet/io/exr_info.h"
#include "rivulet/io/plate_sequence.h"

namespace rivulet::comp {

namespace fs = std::filesystem;

namespace {

bool has(const std::vector<int>& sorted, int f) {
  return std::binary_search(sorted.begin(), sorted.end(), f);
}

// The one output check (core/output_check.h): every file the job reads, --out for every frame.
void check_comp_outputs(const CompJob& job, const CompPlan& plan) {
  const auto plate = core::FramePattern::parse(job.plate);
  std::vector<int> aov_frames;
  for (int f : plan.frames) {
    for (int h : trail_frames(f, job.trails, plan.aov_frames)) aov_frames.push_back(h);
  }
  core::RunFiles files;
  if (plate.has_token()) {
    files.input("--plate", plate, plan.frames);
  } else {
    files.input("--plate", job.plate);
  }
  files.input("--aov", core::FramePattern::parse(job.aov), aov_frames);
  if (job.mode == CompMode::Raytrace) {
    files.input("--vdb", core::FramePattern::parse(job.vdb), plan.frames);
  }
  files.input("--corner-pin", job.corner_pin).input("--env", job.env);
  if (!job.holdout.empty()) {
    files.input("--holdout", core::FramePattern::parse(job.holdout), plan.frames);
  }
  if (job.ocio) files.input("--ocio", *job.ocio);
  files.output("--out", core::FramePattern::parse(job.out), plan.frames);
  files.output("--json", job.json);
  files.check({job.no_clobber});
}

// The options on their own: what is required, what excludes what, what must exist.
void check_options(const CompJob& job) {
  if (job.plate.empty()) throw UsageError("--plate is required");
  if (job.plate_colorspace.empty()) throw UsageError("--plate-colorspace is required");
  if (job.aov.empty()) throw UsageError("--aov is required");
  if (job.out.empty()) throw UsageError("--out is required");
  if (job.mode == CompMode::Raytrace && job.vdb.empty()) {
    throw UsageError("--mode raytrace needs --vdb (the droplets level sets of the sim)");
  }
  if (!job.corner_pin.empty() && job.fit != FitMode::None) {
    throw UsageError("--corner-pin and --fit both place the pane: give one of them");
  }
  if (!job.out_color.display.empty() && job.out_color.view.empty()) {
    throw UsageError("--display needs --view");
  }
  if (job.out_color.display.empty() && !job.out_color.view.empty()) {
    throw UsageError("--view needs --display");
  }
  if (!job.out_color.display.empty() && !job.out_color.colorspace.empty()) {
    throw UsageError(
        "--display/--view and --out-colorspace both choose the output's colours: give one");
  }
  if (!(job.look.fog >= 0 && job.look.fog <= 1)) {  // NaN too
    throw UsageError(fmt::format("--fog {}: expected a density from 0 to 1", job.look.fog));
  }
  if (!job.compression.empty()) {
    const int c = io::parse_exr_compression(job.compression, "--compression");
    if (io::exr_compression_is_lossy(c) && writes_data_layers(job)) {
      throw UsageError(
          fmt::format("--compression {} is lossy and would change the data layers (stmap, motion, "
                      "cryptomatte); "
                      "use a lossless one (zip, zips, piz, rle, none) with them",
                      job.compression));
    }
  }
  if (!job.env.empty() && !fs::exists(job.env)) {
    throw IoError(fmt::format("--env '{}' does not exist", job.env));
  }
}

// The frames to render and the frames on disk: each frame once, every one in the plate
// (unless its gaps are filled) and in the AOVs, else an error naming both ranges.
CompPlan plan_frames(const CompJob& job) {
  const auto plate = core::FramePattern::parse(job.plate);
  const auto aov = core::FramePattern::parse(job.aov);
  CompPlan plan;
  plan.aov_frames = aov.frames_on_disk();
  if (plate.has_token()) plan.plate_frames = plate.frames_on_disk();
  plan.frames = job.frames.empty() ? plan.aov_frames : core::parse_frame_list(job.frames);
  {
    std::vector<int> sorted = plan.frames;
    std::sort(sorted.begin(), sorted.end());
    const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
    if (twice != sorted.end()) {
      throw FrameError(
          fmt::format("--frames '{}' names frame {} more than once (each frame is "
                      "rendered once)",
                      job.frames, *twice));
    }
  }
  if (plan.frames.empty()) {
    throw FrameError(fmt::format("no AOV frames found for '{}'", job.aov));
  }
  core::output_pattern("--out", job.out, plan.frames.size());
  if (!plate.has_token() && !fs::exists(job.plate)) {
    throw IoError(fmt::format("plate '{}' does not exist", job.plate));
  }
  const bool plate_gaps_ok =
      io::parse_missing_frames(job.missing_frames) != io::MissingFrames::Error;
  std::vector<int> bad_plate, bad_aov;
  for (int f : plan.frames) {
    if (plate.has_token() && !plate_gaps_ok && !has(plan.plate_frames, f)) bad_plate.push_back(f);
    if (!has(plan.aov_frames, f)) bad_aov.push_back(f);
  }
  if (!bad_plate.empty() || !bad_aov.empty()) {
    const std::string asked = job.frames.empty() ? "the AOV frames" : "--frames " + job.frames;
    if (!bad_aov.empty() && bad_plate.empty() && !plan.aov_frames.empty() &&
        bad_aov.front() > plan.aov_frames.front() && bad_aov.back() < plan.aov_frames.back()) {
      throw FrameError(
          fmt::format("AOV frame {} is missing: '{}' does not exist (the AOVs '{}' "
                      "have frames {})",
                      bad_aov.front(), aov.expand(bad_aov.front()), job.aov,
                      core::describe_frames(plan.aov_frames)));
    }
    throw FrameError(fmt::format(
        "frame ranges do not match: the plate '{}' has frames {} and the AOVs '{}' have frames "
        "{}, but {} asks for {} (missing from the plate: {}; from the AOVs: {})",
        job.plate, plate.has_token() ? core::describe_frames(plan.plate_frames) : "(a still)",
        job.aov, core::describe_frames(plan.aov_frames), asked, core::describe_frames(plan.frames),
        core::describe_frames(bad_plate), core::describe_frames(bad_aov)));
  }
  return plan;
}

// Every file each frame reads beside its plate: holdout mattes, corner pins, the AOVs of its
// trails, the VDBs for raytrace.
void check_frame_inputs(const CompJob& job, CompPlan& plan) {
  const auto aov = core::FramePattern::parse(job.aov);
  if (!job.holdout.empty()) {
    const auto holdout = core::FramePattern::parse(job.holdout);
    for (int f : plan.frames) {
      const std::string h = holdout.expand(f);
      if (!fs::exists(h)) {
        throw FrameError(fmt::format("holdout frame {} is missing: '{}' does not exist", f, h));
      }
    }
  }
  if (!job.corner_pin.empty()) {
    plan.corner_pin = std::make_shared<const CornerPinTrack>(CornerPinTrack::read(job.corner_pin));
    for (int f : plan.frames) plan.corner_pin->corners(f);  // every frame pinned
  }
  for (int f : plan.frames) {
    for (int h : trail_frames(f, job.trails, plan.aov_frames)) {
      if (!has(plan.aov_frames, h)) {
        throw FrameError(
            fmt::format("AOV frame {} (for the trails of frame {}) is missing: '{}' "
                        "does not exist (the AOVs have frames {})",
                        h, f, aov.expand(h), core::describe_frames(plan.aov_frames)));
      }
    }
    if (job.mode == CompMode::Raytrace) {
      const std::string v = core::FramePattern::parse(job.vdb).expand(f);
      if (!fs::exists(v)) {
        throw FrameError(fmt::format("VDB frame {} is missing: '{}' does not exist", f, v));
      }
    }
  }
}

}  // namespace

std::vector<int> trail_frames(int frame, const TrailOptions& trails,
                              const std::vector<int>& aov_frames) {
  std::vector<int> out;
  const int first_on_disk = aov_frames.empty() ? frame : aov_frames.front();
  for (int f = frame - std::max(1, trails.frames) + 1; f < frame; ++f) {
    if (f >= first_on_disk) out.push_back(f);
  }
  out.push_back(frame);
  return out;
}

bool writes_data_layers(const CompJob& job) {
  return job.layers.stmap || job.layers.motion || job.layers.cryptomatte;
}

CompPlan plan_comp_job(const CompJob& job) {
  check_options(job);
  CompPlan plan = plan_frames(job);
  check_frame_inputs(job, plan);
  check_comp_outputs(job, plan);
  return plan;
}

}  // namespace rivulet::comp
