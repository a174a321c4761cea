// Reading a corner-pin track (four corners per frame). See corner_pin.h.
#include "rivulet/comp/corner_pin.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <vector>

#include <fmt/format.h>

#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"

namespace rivulet::comp {

namespace {

// The fields of a line, split at spaces, tabs and commas, comment removed.
std::vector<std::string> fields_of(std::string line) {
  const std::size_t hash = line.find('#');
  if (hash != std::string::npos) line.erase(hash);
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

bool to_double(const std::string& s, double& v) {
  char* end = nullptr;
  errno = 0;
  v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(v);
}

}  // namespace

CornerPinTrack CornerPinTrack::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(fmt::format("cannot read corner pin file '{}'", path));
  CornerPinTrack track;
  track.path_ = path;
  static const char* kNames[8] = {"blx", "bly", "brx", "bry", "trx", "try", "tlx", "tly"};
  std::string line;
  int number = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++number;
    const std::vector<std::string> f = fields_of(line);
    if (f.empty()) continue;
    double v = 0;
    if (first && !to_double(f[0], v)) {
      first = false;
      continue;  // a header line
    }
    first = false;
    const std::string where = fmt::format("corner pin file '{}' line {}", path, number);
    double frame_value = 0;
    if (!to_double(f[0], frame_value) || frame_value != std::floor(frame_value) ||
        std::abs(frame_value) > 1e8) {
      throw ValueError(fmt::format("{}: frame '{}' is not a whole number", where, f[0]));
    }
    const int frame = static_cast<int>(frame_value);
    if (f.size() != 9) {
      throw ValueError(fmt::format(
          "{} (frame {}): {} values, expected 9 (frame blx bly brx bry trx try tlx tly)", where,
          frame, f.size()));
    }
    std::array<Vec2, 4> c;
    for (int k = 0; k < 8; ++k) {
      if (!to_double(f[static_cast<std::size_t>(k + 1)], v)) {
        throw ValueError(fmt::format("{} (frame {}): {} = '{}' is not a finite number", where,
                                     frame, kNames[k], f[static_cast<std::size_t>(k + 1)]));
      }
      c[static_cast<std::size_t>(k / 2)][k % 2] = v;
    }
    if (track.corners_.count(frame)) {
      throw ValueError(fmt::format("{}: frame {} is given again (first on line {})", where, frame,
                                   track.lines_[frame]));
    }
    track.corners_[frame] = c;
    track.lines_[frame] = number;
  }
  if (track.corners_.empty()) {
    throw ValueError(fmt::format("corner pin file '{}' has no frames", path));
  }
  return track;
}

const std::array<Vec2, 4>& CornerPinTrack::corners(int frame) const {
  const auto it = corners_.find(frame);
  if (it == corners_.end()) {
    std::vector<int> frames;
    for (const auto& [f, c] : corners_) frames.push_back(f);
    throw FrameError(
        fmt::format("corner pin file '{}' has no corners for frame {} (it has frames {})", path_,
                    frame, core::describe_frames(frames)));
  }
  return it->second;
}

Homography CornerPinTrack::homography(int frame, double virtual_w, double virtual_h,
                                      double display_h) const {
  const std::array<Vec2, 4>& c = corners(frame);
  std::array<Vec2, 4> down = c;
  for (Vec2& p : down) p.y = display_h - p.y;
  try {
    return Homography::rect_to_quad(virtual_w, virtual_h, down);
  } catch (Error& e) {
    e.add_context(fmt::format(
        "corner pin file '{}' line {} (frame {}: {:g} {:g}  {:g} {:g}  {:g} {:g}  {:g} {:g})",
        path_, lines_.at(frame), frame, c[0].x, c[0].y, c[1].x, c[1].y, c[2].x, c[2].y, c[3].x,
        c[3].y));
    throw;
  }
}

}  // namespace rivulet::comp
