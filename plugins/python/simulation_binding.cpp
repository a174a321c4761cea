// rivulet.Simulation (docs/python.md "Simulation"): the droplet simulation of a Config, stepped
// frame by frame, sought forwards or back through checkpoints, resumed from a checkpoint file;
// the current frame's drops as a numpy structured array (the columns of `rivulet sim --points`),
// its AOVs as numpy arrays, and its AOV EXR and VDB written as `rivulet sim --aov/--vdb` write
// them. Simulating releases the GIL (long_call.h); a mutex keeps one call at a time per object.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aov_arrays.h"
#include "bindings.h"
#include "loaded_config.h"
#include "long_call.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/version.h"
#include "rivulet/field/aov_frame.h"
#include "rivulet/field/height_field.h"
#include "rivulet/io/aov_writer.h"
#include "rivulet/io/vdb_writer.h"
#include "rivulet/sim/checkpoint.h"
#include "rivulet/sim/on_pane.h"
#include "rivulet/sim/simulation.h"

namespace py = pybind11;

namespace rivulet::python {
namespace {

/// One row of Simulation.drops(): the columns of `rivulet sim --points`.
struct DropRecord {
  std::uint64_t id;
  double x_m, y_m, vx_m_s, vy_m_s, volume_ul;
  bool moving;
};

constexpr int kDefaultAovWidth = 1024;  // as `rivulet sim --aov` without --resolution

class PySimulation {
 public:
  PySimulation(std::shared_ptr<LoadedConfig> config, const std::string& checkpoints,
               int checkpoint_every)
      : config_(std::move(config)), maps_(config_->load_maps()), every_(checkpoint_every) {
    if (every_ < 1) throw UsageError(fmt::format("checkpoint_every {} must be at least 1", every_));
    if (!checkpoints.empty()) checkpoints_ = core::FramePattern::parse(checkpoints);
    restart();
  }

  const LoadedConfig& config() const { return *config_; }
  std::shared_ptr<LoadedConfig> config_ptr() const { return config_; }
  std::optional<std::string> checkpoint_pattern() const {
    if (!checkpoints_) return std::nullopt;
    return checkpoints_->text();
  }

  std::int64_t frame() {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    return sim_->frame();
  }

  /// Simulates `frames` more frames.
  std::int64_t step(int frames, const py::object& progress) {
    if (frames < 0) throw UsageError(fmt::format("step({}): frames must be 0 or more", frames));
    LongCall call(progress, frames);
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    return run_frames(frames, call);
  }

  /// Goes to `frame`: forwards by simulating, backwards from the latest checkpoint at or before
  /// it (from the start when there is none).
  std::int64_t seek(std::int64_t frame, const py::object& progress) {
    LongCall call(progress, 0);
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    const std::int64_t first = sim_->first_simulated_frame() - 1;
    if (frame < first)
      throw FrameError(fmt::format(
          "seek({}): the simulation starts after frame {} (time.start_frame = {}, "
          "time.preroll_s = {})",
          frame, first, config_->params.time.start_frame, config_->params.time.preroll_s));
    if (frame < sim_->frame()) rewind_to(frame);
    const int todo = static_cast<int>(frame - sim_->frame());
    call.set_total(todo);
    return run_frames(todo, call);
  }

  void save_checkpoint(const std::string& path) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    sim::write_checkpoint(path, sim_->snapshot(), config_->hash);
  }

  /// Continues from a checkpoint file (made with the same config).
  void restore(const std::string& path) {
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    with_context("restore " + path, [&] {
      sim::SimState state = sim::read_checkpoint(path, config_->hash);
      sim_->restore(std::move(state));
    });
  }

  py::array drops() {
    std::vector<DropRecord> rows;
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      rows.reserve(sim_->drops().size());
      for (const sim::Droplet& d : sim_->drops())
        rows.push_back({d.id, d.x_m, d.y_m, d.vx_m_s, d.vy_m_s, d.volume_m3 * 1e9, d.moving});
    }
    py::array_t<DropRecord> out(static_cast<py::ssize_t>(rows.size()));
    std::copy(rows.begin(), rows.end(), out.mutable_data());
    return std::move(out);
  }

  py::dict stats() {
    sim::FrameStats s;
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      s = sim_->stats();
    }
    constexpr double kUl = 1e9;
    py::dict d;
    d["frame"] = s.frame;
    d["drops"] = s.drops;
    d["moving"] = s.moving;
    d["drops_ul"] = s.drops_m3 * kUl;
    d["film_ul"] = s.film_m3 * kUl;
    d["coverage"] = s.coverage;
    d["emitted_count"] = s.budget.emitted_count;
    d["emitted_ul"] = s.budget.emitted_m3 * kUl;
    d["evaporated_ul"] = s.budget.evaporated_m3 * kUl;
    d["removed_ul"] = s.budget.removed_m3 * kUl;
    return d;
  }

  py::dict aovs(const std::optional<std::pair<int, int>>& resolution) {
    field::AovFrame frame;
    {
      py::gil_scoped_release nogil;
      std::lock_guard<std::mutex> lock(mutex_);
      frame = rasterise(resolution);
    }
    return aov_planes_to_dict(frame);
  }

  void write_aov(const std::string& path, const std::optional<std::pair<int, int>>& resolution,
                 const std::string& compression, const std::string& command_line) {
    const io::AovCompression c = io::parse_aov_compression(compression);
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    const field::AovFrame frame = rasterise(resolution);
    io::write_aov_exr(path, frame, header(command_line), c);
  }

  void write_vdb(const std::string& path, double voxel_mm, bool velocity, bool points,
                 const std::string& command_line) {
    constexpr double kMinVoxelMm = 0.001, kMaxVoxelMm = 100;
    if (!(voxel_mm >= kMinVoxelMm && voxel_mm <= kMaxVoxelMm))
      throw UsageError(fmt::format("voxel_mm {}: expected a voxel size from {} to {} mm", voxel_mm,
                                   kMinVoxelMm, kMaxVoxelMm));
    io::VdbOptions options;
    options.voxel_m = voxel_mm * 1e-3;
    options.velocity = velocity;
    options.points = points;
    py::gil_scoped_release nogil;
    std::lock_guard<std::mutex> lock(mutex_);
    const std::vector<sim::Droplet> drops = on_glass();
    const field::HeightField height(drops, &sim_->film(), field_options());
    io::write_vdb(path, height, header(command_line), options);
  }

 private:
  // With the mutex held and the GIL released.
  std::int64_t run_frames(int frames, LongCall& call) {
    for (int k = 0; k < frames; ++k) {
      simulate_next();
      call.step(static_cast<int>(sim_->frame()));
    }
    return sim_->frame();
  }

  void restart() { sim_ = std::make_unique<sim::Simulation>(config_->params, maps_); }

  void simulate_next() {
    const std::int64_t next = sim_->frame() + 1;
    with_context(fmt::format("frame {}", next), [&] {
      sim_->advance_to(next);
      if (checkpoints_ && next >= config_->params.time.start_frame && next % every_ == 0)
        sim::write_checkpoint(checkpoints_->expand(static_cast<int>(next)), sim_->snapshot(),
                              config_->hash);
    });
  }

  void rewind_to(std::int64_t frame) {
    restart();
    if (!checkpoints_) return;
    for (std::int64_t f = frame; f > sim_->frame(); --f) {
      const std::string path = checkpoints_->expand(static_cast<int>(f));
      std::error_code ec;
      if (!std::filesystem::exists(path, ec)) continue;
      with_context("checkpoint " + path,
                   [&] { sim_->restore(sim::read_checkpoint(path, config_->hash)); });
      return;
    }
  }

  // The drops on the glass (sim/on_pane.h), as `rivulet sim` writes them.
  std::vector<sim::Droplet> on_glass() const {
    const sim::SimParams& p = config_->params;
    return sim::drops_on_pane(sim_->drops(), p.pane.width_m, p.pane.height_m);
  }

  field::HeightFieldOptions field_options() const {
    field::HeightFieldOptions o;
    o.blend_fraction = sim_->params().surface.merge_blend;
    return o;
  }

  field::AovFrame rasterise(const std::optional<std::pair<int, int>>& resolution) const {
    const sim::PaneParams& pane = config_->params.pane;
    int w = kDefaultAovWidth;
    int h =
        std::max(1, static_cast<int>(std::lround(kDefaultAovWidth * pane.height_m / pane.width_m)));
    if (resolution) std::tie(w, h) = *resolution;
    constexpr int kMaxResolution = 32768;
    if (w < 1 || h < 1 || w > kMaxResolution || h > kMaxResolution)
      throw UsageError(fmt::format("resolution ({}, {}): expected 1 to {} pixels each way", w, h,
                                   kMaxResolution));
    const std::vector<sim::Droplet> drops = on_glass();
    const field::HeightField height(drops, &sim_->film(), field_options());
    field::AovOptions options;
    options.face = face();
    options.fps = config_->params.time.fps;
    return field::rasterise_aovs(height, &sim_->grid(),
                                 field::RasterSpec{w, h, pane.width_m, pane.height_m}, options);
  }

  sim::DropsSide face() const { return config_->params.pane.drops_side; }

  io::AovHeader header(const std::string& command_line) const {
    io::AovHeader h;
    h.frame = static_cast<int>(sim_->frame());
    h.fps = config_->params.time.fps;
    h.pane_width_m = config_->params.pane.width_m;
    h.pane_height_m = config_->params.pane.height_m;
    h.drops_side = face();
    h.glass_thickness_m = config_->params.pane.glass_thickness_m;
    h.version = rivulet::version();
    h.config_hash = config_->hash;
    h.command_line = command_line;
    return h;
  }

  std::shared_ptr<LoadedConfig> config_;
  sim::SimMaps maps_;
  std::optional<core::FramePattern> checkpoints_;
  int every_ = 1;
  std::unique_ptr<sim::Simulation> sim_;
  std::mutex mutex_;
};

}  // namespace

void bind_simulation(py::module_& m) {
  PYBIND11_NUMPY_DTYPE(DropRecord, id, x_m, y_m, vx_m_s, vy_m_s, volume_ul, moving);
  using Resolution = std::optional<std::pair<int, int>>;
  const char* kCommandLine = "rivulet (Python)";
  py::class_<PySimulation>(m, "Simulation",
                           "The droplet simulation of a Config. `frame` is the last completed "
                           "frame; step() and seek() simulate (releasing the GIL; Ctrl-C stops "
                           "after a whole frame with KeyboardInterrupt).")
      .def(py::init([](std::shared_ptr<LoadedConfig> config, const std::string& checkpoints,
                       int checkpoint_every) {
             return std::make_unique<PySimulation>(std::move(config), checkpoints,
                                                   checkpoint_every);
           }),
           py::arg("config"), py::kw_only(), py::arg("checkpoints") = "",
           py::arg("checkpoint_every") = 1,
           "A simulation before its first frame. `checkpoints`: a pattern "
           "('state.####.ckpt'); every `checkpoint_every`-th frame from time.start_frame on "
           "(not the preroll) is checkpointed there as it is simulated, and seek() back starts "
           "from the latest one at or before the target.")
      .def_static(
          "resume",
          [](std::shared_ptr<LoadedConfig> config, const std::string& checkpoint,
             const std::string& checkpoints, int checkpoint_every) {
            auto s =
                std::make_unique<PySimulation>(std::move(config), checkpoints, checkpoint_every);
            s->restore(checkpoint);
            return s;
          },
          py::arg("config"), py::arg("checkpoint"), py::kw_only(), py::arg("checkpoints") = "",
          py::arg("checkpoint_every") = 1,
          "A simulation continuing from the checkpoint file `checkpoint` (as `rivulet sim "
          "--resume`); raises ValueError when it was made with another config.")
      .def_property_readonly("config", &PySimulation::config_ptr, "The Config it simulates.")
      .def_property_readonly("checkpoints", &PySimulation::checkpoint_pattern,
                             "The checkpoint pattern, or None.")
      .def_property_readonly("frame", &PySimulation::frame,
                             "The last completed frame (time.start_frame - preroll - 1 before "
                             "the first step).")
      .def("step", &PySimulation::step, py::arg("frames") = 1, py::kw_only(),
           py::arg("progress") = py::none(),
           "Simulates `frames` more frames and returns the frame reached. `progress`: "
           "progress(done, total, frame), called after each frame.")
      .def("seek", &PySimulation::seek, py::arg("frame"), py::kw_only(),
           py::arg("progress") = py::none(),
           "Goes to the end of `frame`: forwards by simulating, backwards from the latest "
           "checkpoint at or before it (or from the start). Returns the frame.")
      .def("save_checkpoint", &PySimulation::save_checkpoint, py::arg("path"),
           "Writes the current state to the checkpoint file `path` (as `rivulet sim "
           "--checkpoint`).")
      .def("restore", &PySimulation::restore, py::arg("path"),
           "Replaces the state with that of the checkpoint file `path`.")
      .def("drops", &PySimulation::drops,
           "The drops of the current frame as a numpy structured array with the columns of "
           "`rivulet sim --points`: id (uint64), x_m, y_m, vx_m_s, vy_m_s, volume_ul (float64), "
           "moving (bool).")
      .def("stats", &PySimulation::stats,
           "The frame's figures as in `rivulet sim --json`: drops, moving, drops_ul, film_ul, "
           "coverage, emitted_count, emitted_ul, evaporated_ul, removed_ul.")
      .def("aovs", &PySimulation::aovs, py::arg("resolution") = Resolution{},
           "The AOVs of the current frame: a dict from channel name ('mask.Y', 'thickness.Y', "
           "'N.X', ...) to a float32 array of shape (height, width), row 0 at the top. "
           "`resolution`: (width, height); default 1024 wide at the pane's aspect.")
      .def("write_aov", &PySimulation::write_aov, py::arg("path"),
           py::arg("resolution") = Resolution{}, py::kw_only(), py::arg("compression") = "zip",
           py::arg("command_line") = kCommandLine,
           "Writes the current frame's AOV EXR to `path` as `rivulet sim --aov` does.")
      .def("write_vdb", &PySimulation::write_vdb, py::arg("path"), py::kw_only(),
           py::arg("voxel_mm") = 0.25, py::arg("velocity") = false, py::arg("points") = false,
           py::arg("command_line") = kCommandLine,
           "Writes the current frame's VDB (the `droplets` level set; `velocity`, `points`: "
           "also those grids) to `path` as `rivulet sim --vdb` does.")
      .def("__repr__", [](PySimulation& s) {
        return fmt::format("<rivulet.Simulation frame={} hash={}>", s.frame(), s.config().hash);
      });
}

}  // namespace rivulet::python
