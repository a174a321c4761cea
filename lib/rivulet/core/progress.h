/// @file progress.h
/// @brief Progress of long work: a bar with an ETA on a terminal, plain lines when the output is a
/// file or a pipe (farm logs: "rivulet sim: frame 1001 (1/2) 0.42 s out/drops.1001.exr", one a
/// frame, the form `rivulet farm task` prints too), nothing with -q.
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

  /// Names the command in plain lines: "rivulet CMD: ..." (DESIGN.md "CLI", docs/cli.md).
  void set_command(const std::string& command);
  /// One step done; `item` (a frame number, a file name) is shown after the count.
  void step(const std::string& item = "");
  /// Frame `frame` done, its file `output` written (may be empty) in `seconds` (< 0: the time
  /// since the last step). Plain: "rivulet CMD: frame F (k/n) S.SS s OUTPUT"; a bar step on a
  /// terminal.
  void frame_done(long long frame, const std::string& output, double seconds = -1);
  /// A line of its own ("rivulet sim: preroll 1-1000"), above the bar on a terminal; not when
  /// quiet.
  void note(const std::string& text);
  /// Ends the bar's line (a terminal) and stops reporting; called by the destructor too.
  void finish();
  int done() const { return done_; }

 private:
  void draw(const std::string& item, bool final_draw);

  std::string line_start() const;

  std::string label_;
  std::string command_;
  int total_;
  bool quiet_;
  std::ostream& out_;
  bool terminal_;
  std::function<double()> clock_s_;
  double start_s_ = 0;
  double last_draw_s_ = -1e300;
  double last_step_s_ = 0;
  int done_ = 0;
  bool finished_ = false;
  bool undrawn_ = false;  // a step since the last draw
  std::string last_item_;
  std::mutex mutex_;
};

/// "0:07", "12:05", "1:02:03": seconds as [h:]mm:ss, rounded to the second.
std::string format_duration(double seconds);

}  // namespace rivulet::core
