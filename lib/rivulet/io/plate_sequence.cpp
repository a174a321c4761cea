// Plate sequences: frame patterns and lists from core/frames.h, missing-frame policies.
#include "rivulet/io/plate_sequence.h"

#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfRationalAttribute.h>
#include <OpenEXR/ImfTimeCodeAttribute.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::io {

namespace {
bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

// `tc` moved on by `frames` at `rate` frames a second (non-drop-frame counting), wrapping at 24 h.
Imf::TimeCode shifted(Imf::TimeCode tc, int frames, int rate) {
  const long long day = 24LL * 3600 * rate;
  long long total = ((tc.hours() * 60LL + tc.minutes()) * 60 + tc.seconds()) * rate + tc.frame();
  total = ((total + frames) % day + day) % day;
  tc.setFrame(static_cast<int>(total % rate));
  tc.setSeconds(static_cast<int>(total / rate % 60));
  tc.setMinutes(static_cast<int>(total / rate / 60 % 60));
  tc.setHours(static_cast<int>(total / rate / 3600));
  return tc;
}

// A frame standing in for another carries the metadata of the frame it stands for: `rivulet/frame`
// set to it, the timecode moved on by the frames between them at the plate's framesPerSecond
// (rounded to the nominal rate: 23.976 counts 24); a timecode without a rate is dropped rather
// than left wrong.
void restamp(Plate& plate, int frame, int stand_in) {
  int rate = 0;
  if (const PlateAttribute* a = plate.find_attribute("framesPerSecond")) {
    if (const auto* r = dynamic_cast<const Imf::RationalAttribute*>(a->value.get())) {
      const double fps = r->value().d ? double(r->value()) : 0.0;
      if (fps > 0 && fps < 1000) rate = static_cast<int>(std::lround(fps));
    }
  }
  std::vector<PlateAttribute> kept;
  for (PlateAttribute& a : plate.metadata) {
    if (a.name == "rivulet/frame") {
      a.value = std::make_shared<Imf::IntAttribute>(frame);
    } else if (const auto* tc = dynamic_cast<const Imf::TimeCodeAttribute*>(a.value.get())) {
      if (rate <= 0) continue;
      a.value =
          std::make_shared<Imf::TimeCodeAttribute>(shifted(tc->value(), frame - stand_in, rate));
    }
    kept.push_back(std::move(a));
  }
  plate.metadata = std::move(kept);
}
}  // namespace

MissingFrames parse_missing_frames(const std::string& text) {
  if (text == "error") return MissingFrames::Error;
  if (text == "black") return MissingFrames::Black;
  if (text == "hold") return MissingFrames::Hold;
  throw UsageError(fmt::format("--missing-frames '{}': expected error, black or hold", text));
}

std::string to_string(MissingFrames policy) {
  switch (policy) {
    case MissingFrames::Black:
      return "black";
    case MissingFrames::Hold:
      return "hold";
    case MissingFrames::Error:
      break;
  }
  return "error";
}

PlateSequence::PlateSequence(const std::string& pattern, const std::vector<int>& frames,
                             PlateSequenceOptions options)
    : text_(pattern), options_(std::move(options)) {
  std::error_code ec;
  literal_ = std::filesystem::is_regular_file(pattern, ec);
  if (!literal_) pattern_ = core::FramePattern::parse(pattern);
  if (pattern_.has_token()) on_disk_ = pattern_.frames_on_disk();
  if (!frames.empty()) {
    frames_ = frames;
  } else if (pattern_.has_token()) {
    frames_ = on_disk_;
    if (frames_.empty()) {
      throw FrameError(fmt::format("plate sequence '{}': no frames found on disk", pattern));
    }
  } else {
    frames_ = {0};
  }
}

std::string PlateSequence::path_of(int frame) const {
  return literal_ ? text_ : pattern_.expand(frame);
}

std::optional<int> PlateSequence::nearest_existing(int frame, bool earlier_first) const {
  const auto after = std::upper_bound(on_disk_.begin(), on_disk_.end(), frame);
  std::optional<int> earlier, later;
  if (after != on_disk_.begin()) earlier = *std::prev(after);
  if (after != on_disk_.end()) later = *after;
  if (earlier_first) return earlier ? earlier : later;
  if (!earlier) return later;
  if (!later) return earlier;
  return frame - *earlier <= *later - frame ? earlier : later;
}

Plate PlateSequence::read(int frame, PlateSource* source) const {
  const std::string path = path_of(frame);
  if (exists(path) || options_.missing == MissingFrames::Error) {
    if (!exists(path)) {
      throw FrameError(fmt::format("plate frame {} is missing: '{}' does not exist", frame, path));
    }
    Plate plate = read_plate(path, options_.read);
    plate.frame = frame;
    if (source) *source = PlateSource::File;
    return plate;
  }
  const auto stand_in = nearest_existing(frame, options_.missing == MissingFrames::Hold);
  if (!stand_in) {
    throw FrameError(fmt::format(
        "plate frame {} is missing ('{}') and no frame of '{}' exists to take its place", frame,
        path, text_));
  }
  Plate plate = with_context(fmt::format("standing in for missing plate frame {}", frame),
                             [&] { return read_plate(path_of(*stand_in), options_.read); });
  plate.frame = frame;
  restamp(plate, frame, *stand_in);
  if (options_.missing == MissingFrames::Black) {
    std::fill(plate.rgba.begin(), plate.rgba.end(), 0.0f);
    if (!plate.has_alpha) {
      for (std::size_t i = 3; i < plate.rgba.size(); i += 4) plate.rgba[i] = 1.0f;
    }
    plate.nonfinite_replaced = 0;
    if (source) *source = PlateSource::Black;
  } else if (source) {
    *source = PlateSource::Held;
  }
  return plate;
}

}  // namespace rivulet::io
