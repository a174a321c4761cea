// Progress reporting: a redrawn bar with an ETA (elapsed / done × remaining) on a terminal, one
// plain line per step otherwise, silent when quiet.
#include "rivulet/core/progress.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

namespace rivulet::core {

namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr int kBarWidth = 30;
constexpr double kRedrawInterval_s = 0.1;

}  // namespace

std::string format_duration(double seconds) {
  const long long total = std::llround(std::max(0.0, seconds));
  const long long h = total / 3600, m = total / 60 % 60, s = total % 60;
  if (h > 0) return fmt::format("{}:{:02d}:{:02d}", h, m, s);
  return fmt::format("{}:{:02d}", m, s);
}

Progress::Progress(std::string label, int total, bool quiet)
    : Progress(std::move(label), total, quiet, std::cerr, ::isatty(STDERR_FILENO) != 0) {}

Progress::Progress(std::string label, int total, bool quiet, std::ostream& out, bool terminal,
                   std::function<double()> clock_s)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      out_(out),
      terminal_(terminal),
      clock_s_(clock_s ? std::move(clock_s) : steady_seconds) {
  start_s_ = clock_s_();
  last_step_s_ = start_s_;
}

Progress::~Progress() {
  finish();
}

void Progress::set_command(const std::string& command) {
  std::lock_guard<std::mutex> lock(mutex_);
  command_ = command;
}

std::string Progress::line_start() const {
  return command_.empty() ? std::string() : "rivulet " + command_ + ": ";
}

void Progress::note(const std::string& text) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (quiet_ || finished_) return;
  if (terminal_) out_ << "\r\x1b[K";
  out_ << line_start() << text << '\n' << std::flush;
  if (terminal_ && done_ > 0) draw(last_item_, false);
}

void Progress::frame_done(long long frame, const std::string& output, double seconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (finished_) return;
  const double now = clock_s_();
  if (seconds < 0) seconds = now - last_step_s_;
  last_step_s_ = now;
  if (quiet_ || terminal_) {
    lock.unlock();
    step(std::to_string(frame));
    return;
  }
  ++done_;
  last_item_ = std::to_string(frame);
  out_ << line_start() << label_ << ' ' << frame << " (" << done_;
  if (total_ > 0) out_ << '/' << total_;
  out_ << fmt::format(") {:.2f} s", seconds);
  if (!output.empty()) out_ << ' ' << output;
  out_ << '\n' << std::flush;
}

void Progress::step(const std::string& item) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  ++done_;
  last_item_ = item;
  if (quiet_) return;
  if (!terminal_) {
    out_ << line_start() << label_ << ' ' << done_;
    if (total_ > 0) out_ << '/' << total_;
    if (!item.empty()) out_ << ' ' << item;
    out_ << '\n' << std::flush;
    return;
  }
  const double now = clock_s_();
  if (now - last_draw_s_ >= kRedrawInterval_s || done_ == total_) {
    last_draw_s_ = now;
    draw(item, false);
    undrawn_ = false;
  } else {
    undrawn_ = true;
  }
}

void Progress::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (quiet_ || !terminal_) return;
  if (undrawn_ || done_ < total_ || total_ <= 0) draw(last_item_, true);
  out_ << '\n' << std::flush;
}

void Progress::draw(const std::string& item, bool final_draw) {
  const double elapsed = clock_s_() - start_s_;
  std::string line = "\r" + line_start() + label_ + " ";
  if (total_ > 0) {
    const double fraction = std::clamp(static_cast<double>(done_) / total_, 0.0, 1.0);
    const int filled = static_cast<int>(fraction * kBarWidth);
    line += fmt::format("[{}{}] {}/{} {:3d}%", std::string(filled, '#'),
                        std::string(kBarWidth - filled, '-'), done_, total_,
                        static_cast<int>(fraction * 100));
    if (final_draw || done_ >= total_) {
      line += " in " + format_duration(elapsed);
    } else if (done_ > 0) {
      line += " ETA " + format_duration(elapsed / done_ * (total_ - done_));
    }
  } else {
    line += fmt::format("{} in {}", done_, format_duration(elapsed));
  }
  if (!item.empty()) line += " " + item;
  out_ << line << "\x1b[K" << std::flush;
}

}  // namespace rivulet::core
