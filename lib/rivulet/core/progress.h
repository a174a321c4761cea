/// @file progress.h
/// @brief Progress of long work: a bar with an ETA on a terminal, plain "frame 12/240" lines
/// when the output is a file or a pipe (farm logs), nothing with -q.
#pragma once

#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace rivulet::core {

/// Reports `total` steps of work named `label` ("frame"). step() may be called from several
/// threads; each call counts one step done.
class Progress {
 public:
  /// Writes to stderr, as a bar when stderr is a terminal.
  Progress(std::string label, int total, bool quiet);
  /// Writes to `out`, as a bar when `terminal`; `clock_s` gives seconds (for the ETA).
  Progress(std::string label, int total, bool quiet, std::ostream& out, bool terminal,
           std::function<double()> clock_s = {});
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  /// One step done; `item` (a frame number, a file name) is shown after the count.
  void step(const std::string& item = "");
  /// Ends the bar's line (a terminal) and stops reporting; called by the destructor too.
  void finish();
  int done() const { return done_; }

 private:
  void draw(const std::string& item, bool final_draw);

  std::string label_;
  int total_;
  bool quiet_;
  std::ostream& out_;
  bool terminal_;
  std::function<double()> clock_s_;
  double start_s_ = 0;
  double last_draw_s_ = -1e300;
  int done_ = 0;
  bool finished_ = false;
  bool undrawn_ = false;  // a step since the last draw
  std::string last_item_;
  std::mutex mutex_;
};

/// "0:07", "12:05", "1:02:03": seconds as [h:]mm:ss, rounded to the second.
std::string format_duration(double seconds);

}  // namespace rivulet::core
