// Frame lists in oiiotool's grammar (OpenImageIO Filesystem::enumerate_sequence: ranges, x
// steps, y complements, reversed ranges, negative frames) and frame-sequence file patterns with
// Nuke's one-digit-per-# padding.
#include "rivulet/core/frames.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::core {

namespace {

constexpr std::size_t kMaxFrames = 10'000'000;

// Reads an optionally signed integer at `pos`; false when there is none.
bool read_int(const std::string& s, std::size_t& pos, long long& value) {
  const char* begin = s.data() + pos;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin) return false;
  pos += static_cast<std::size_t>(ptr - begin);
  return true;
}

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

void append_item(const std::string& text, const std::string& item, std::vector<int>& frames) {
  const auto fail = [&](const std::string& why) {
    throw FrameError(
        fmt::format("bad frame list '{}': {} in '{}' (expected N, A-B, A-BxS or "
                    "A-ByS, e.g. 1-100x2)",
                    text, why, item));
  };
  const auto check_int = [&](long long v) {
    if (v < -1'000'000'000 || v > 1'000'000'000) fail(fmt::format("frame {} is too large", v));
    return static_cast<int>(v);
  };
  std::size_t pos = 0;
  long long first_ll = 0;
  if (!read_int(item, pos, first_ll)) fail("expected a frame number");
  const int first = check_int(first_ll);
  if (pos == item.size()) {
    frames.push_back(first);
    return;
  }
  if (item[pos] != '-') fail(fmt::format("unexpected '{}'", item.substr(pos)));
  ++pos;
  long long last_ll = 0;
  if (!read_int(item, pos, last_ll)) fail("expected a frame number after '-'");
  int last = check_int(last_ll);
  int from = first;
  long long step = 1;
  bool complement = false;
  if (pos < item.size()) {
    if (item[pos] != 'x' && item[pos] != 'y')
      fail(fmt::format("unexpected '{}'", item.substr(pos)));
    complement = item[pos] == 'y';
    ++pos;
    if (!read_int(item, pos, step)) fail("expected a step after 'x' or 'y'");
    if (pos != item.size()) fail(fmt::format("unexpected '{}'", item.substr(pos)));
    if (step == 0) fail("the step is 0");
    if (step > 1'000'000'000 || step < -1'000'000'000) fail("the step is too large");
  }
  // As oiiotool: a negative step on an increasing range counts down from its end.
  if (step < 0 && from < last) std::swap(from, last);
  const long long stride = from > last ? -std::abs(step) : std::abs(step);
  const long long count = (std::llabs(static_cast<long long>(last) - from)) + 1;
  if (frames.size() + static_cast<std::size_t>(count) > kMaxFrames) {
    fail(fmt::format("more than {} frames", kMaxFrames));
  }
  for (long long f = from, k = 0; k<count; f += stride> 0 ? 1 : -1, ++k) {
    const bool on_step = (f - from) % stride == 0;
    if (on_step != complement) frames.push_back(static_cast<int>(f));
  }
}

}  // namespace

std::vector<int> parse_frame_list(const std::string& text) {
  if (trim(text).empty()) throw FrameError("bad frame list '': no frames given");
  std::vector<int> frames;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string item =
        trim(text.substr(start, comma == std::string::npos ? comma : comma - start));
    if (item.empty()) {
      throw FrameError(fmt::format("bad frame list '{}': empty item between commas", text));
    }
    append_item(text, item, frames);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return frames;
}

std::string describe_frames(const std::vector<int>& frames) {
  if (frames.empty()) return "none";
  std::string out;
  std::size_t i = 0;
  while (i < frames.size()) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += j == i ? fmt::format("{}", frames[i]) : fmt::format("{}-{}", frames[i], frames[j]);
    i = j + 1;
  }
  return out;
}

FramePattern FramePattern::parse(const std::string& text) {
  FramePattern pattern;
  pattern.text_ = text;
  int tokens = 0;
  for (std::size_t i = 0; i < text.size();) {
    std::size_t size = 0;
    int padding = 0;
    if (text[i] == '#' || text[i] == '@') {
      while (i + size < text.size() && text[i + size] == text[i]) ++size;
      padding = static_cast<int>(size);
    } else if (text[i] == '%') {
      std::size_t j = i + 1;
      while (j < text.size() && text[j] >= '0' && text[j] <= '9') ++j;
      const std::string digits = text.substr(i + 1, j - i - 1);
      if (j < text.size() && text[j] == 'd' && (digits.empty() || digits[0] == '0') &&
          digits.size() <= 3) {
        size = j + 1 - i;
        padding = digits.empty() ? 0 : std::stoi(digits);
      }
    }
    if (size == 0) {
      ++i;
      continue;
    }
    if (++tokens > 1) {
      throw FrameError(
          fmt::format("frame pattern '{}' has more than one frame token (#, @ or %0Nd)", text));
    }
    pattern.token_pos_ = i;
    pattern.token_size_ = size;
    pattern.padding_ = padding;
    i += size;
  }
  return pattern;
}

std::string FramePattern::expand(int frame) const {
  if (!has_token()) return text_;
  return text_.substr(0, token_pos_) + fmt::format("{:0{}d}", frame, padding_) +
         text_.substr(token_pos_ + token_size_);
}

std::vector<int> FramePattern::frames_on_disk() const {
  namespace fs = std::filesystem;
  std::vector<int> frames;
  if (!has_token()) return frames;
  const std::size_t slash = text_.find_last_of('/');
  const std::size_t name_start = slash == std::string::npos ? 0 : slash + 1;
  if (token_pos_ < name_start) {
    throw FrameError(fmt::format(
        "frame pattern '{}': the frame token must be in the file name, not in a folder", text_));
  }
  const std::string folder = slash == std::string::npos ? "." : text_.substr(0, slash + 1);
  const std::string prefix = text_.substr(name_start, token_pos_ - name_start);
  const std::string suffix = text_.substr(token_pos_ + token_size_);
  std::error_code ec;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix)) {
      continue;
    }
    const std::string number =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    std::size_t pos = 0;
    long long frame = 0;
    if (!read_int(number, pos, frame) || pos != number.size() || frame < -1'000'000'000 ||
        frame > 1'000'000'000) {
      continue;
    }
    // Only names this pattern would write: 0001 for ####, but not 1 or 00001.
    if (expand(static_cast<int>(frame)).compare(name_start, std::string::npos, name) != 0) continue;
    std::error_code file_ec;
    if (!it->is_directory(file_ec)) frames.push_back(static_cast<int>(frame));
  }
  std::sort(frames.begin(), frames.end());
  return frames;
}

}  // namespace rivulet::core
