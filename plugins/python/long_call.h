/// @file long_call.h
/// @brief How the module's long calls (simulating frames, compositing a range) behave towards
/// Python: the work runs with the GIL released, so other Python threads keep running; between
/// frames the GIL is taken back for a moment to call the optional progress callback and to let
/// Python handle signals, so Ctrl-C stops the call with KeyboardInterrupt after a whole frame.
#pragma once

#include <string>

#include <pybind11/pybind11.h>

namespace rivulet::python {

/// Reports the progress of one long call. Made (and destroyed) with the GIL held; step() is
/// called without it, from the thread that runs the call.
class LongCall {
 public:
  /// `progress`: None or a callable progress(done, total, frame).
  LongCall(pybind11::object progress, int total) : progress_(std::move(progress)), total_(total) {}

  /// One frame done: takes the GIL, calls the callback, raises a pending KeyboardInterrupt (or
  /// the callback's exception) as pybind11::error_already_set.
  void step(int frame) {
    ++done_;
    pybind11::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw pybind11::error_already_set();
    if (!progress_.is_none()) progress_(done_, total_, frame);
  }
  int done() const { return done_; }
  /// For calls that learn their length once they hold their locks.
  void set_total(int total) { total_ = total; }

 private:
  pybind11::object progress_;
  int total_;
  int done_ = 0;
};

}  // namespace rivulet::python
