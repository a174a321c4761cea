// `rivulet demo`: the first five minutes. Renders the procedural night-street plate, writes a
// config extending the `aged-window` preset with rain, then runs the real workflow as child
// processes of this same executable, without a shell: `rivulet sim` (AOV EXRs and VDBs),
// `rivulet comp` (refract, with the film the drops leave) and `rivulet review` (JPEGs through an
// OCIO display/view, a contact sheet, an MP4 when ffmpeg is installed). At the end it prints the
// time of each stage, what it wrote where, and the commands it ran, so the newcomer can redo each
// by hand.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <oneapi/tbb/parallel_for.h>

#include "cli/child_process.h"
#include "cli/command.h"
#include "cli/demo/street_plate.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/progress.h"

namespace rivulet::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kPaneWidthM = 0.32;  // the demo's pane, as wide as the plate shows

struct DemoOptions {
  std::string out_dir = "demo-out";
  int frames = 48;
  std::string resolution = "1280x720";
  std::uint64_t seed = 7;
  double rain_mm_h = 40.0;
  bool no_movie = false;
};

// One step of the demo, as it is reported at the end.
struct Stage {
  std::string name;
  double seconds = 0;
  std::vector<std::string> argv;   // empty for steps done inside this process
  std::vector<std::string> wrote;  // one line per kind of file
};

struct Resolution {
  int width = 0;
  int height = 0;
};

Resolution parse_resolution(const std::string& text) {
  Resolution r;
  char x = 0;
  char rest = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &r.width, &x, &r.height, &rest) != 3 ||
      (x != 'x' && x != 'X') || r.width < 64 || r.height < 64 || r.width > 8192 ||
      r.height > 8192) {
    throw UsageError(fmt::format(
        "--resolution '{}' is not WIDTHxHEIGHT with each side 64 to 8192 (e.g. 1280x720)", text));
  }
  return r;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// "48 EXR (34.5 MB)  out/aov/drops.####.exr": the files of `pattern` on disk for frames
// 1..frames (one file when it has no ####), and their size.
std::string describe_files(const std::string& pattern, int frames) {
  const std::size_t hash = pattern.find("####");
  std::size_t n = 0;
  std::uintmax_t bytes = 0;
  for (int f = 1; f <= (hash == std::string::npos ? 1 : frames); ++f) {
    std::string name = pattern;
    if (hash != std::string::npos) name.replace(hash, 4, fmt::format("{:04d}", f));
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(name, ec);
    if (ec) continue;
    ++n;
    bytes += size;
  }
  std::string kind = fs::path(pattern).extension().string().substr(1);
  for (char& c : kind) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return fmt::format("{} {} ({:.1f} MB)  {}", n, kind, static_cast<double>(bytes) / 1e6, pattern);
}

// What `rivulet NAME` in this build lacks of the options `args` use: {"(the command)"} when the
// command itself is missing. The demo skips a step its build cannot run yet.
std::vector<std::string> missing_options(const CLI::App& root, const std::string& name,
                                         const std::vector<std::string>& args) {
  const auto found =
      root.get_subcommands([&](const CLI::App* sub) { return sub->get_name() == name; });
  if (found.empty()) return {"(the command)"};
  std::vector<std::string> missing;
  for (const std::string& a : args) {
    if (a.rfind("--", 0) == 0 && found.front()->get_option_no_throw(a) == nullptr) {
      missing.push_back(a);
    }
  }
  return missing;
}

class DemoRun {
 public:
  DemoRun(const DemoOptions& options, const CommonOptions& common, const CLI::App& root)
      : options_(options),
        common_(common),
        root_(root),
        res_(parse_resolution(options.resolution)) {
    if (options.frames < 1 || options.frames > 10000) {
      throw UsageError(fmt::format("--frames {} is outside 1 to 10000", options.frames));
    }
    if (!(options.rain_mm_h >= 0.0 && options.rain_mm_h <= 500.0)) {
      throw UsageError(fmt::format("--rain-mm-h {} is outside 0 to 500", options.rain_mm_h));
    }
    // The seed goes into the config as a YAML number, which holds integers exactly to 2^53.
    if (options.seed > (std::uint64_t{1} << 53) - 1) {
      throw UsageError(
          fmt::format("--seed {} is outside 0 to 2^53-1 (9007199254740991)", options.seed));
    }
    out_ = fs::path(options.out_dir);
    frames_ = fmt::format("1-{}", options.frames);
  }

  void run() {
    make_folders();
    render_plate();
    write_config();
    run_sim();
    run_comp();
    run_review();
    report();
  }

 private:
  std::string path(const std::string& relative) const { return (out_ / relative).string(); }

  void say(const std::string& line) const {
    if (!common_.quiet) std::cout << line << std::endl;
  }

  void make_folders() {
    std::error_code ec;
    for (const char* sub : {"plate", "aov", "vdb", "comp", "review"}) {
      fs::create_directories(out_ / sub, ec);
      if (ec) {
        throw IoError(fmt::format("demo: cannot create folder {}: {}", path(sub), ec.message()));
      }
    }
    core::check_writable(path("plate/street.0001.exr"));
  }

  void render_plate() {
    const auto start = std::chrono::steady_clock::now();
    say(fmt::format("== plate: {} frames of a night street, {}x{}, scene-linear ACEScg",
                    options_.frames, res_.width, res_.height));
    StreetPlateSpec spec;
    spec.width = res_.width;
    spec.height = res_.height;
    spec.seed = options_.seed;
    spec.drift_x_px = 2.0 * res_.height / 720.0;
    spec.drift_y_px = 0.0;
    const StreetPlate plate(spec);
    core::Progress progress("plate frame", options_.frames, common_.quiet);
    progress.set_command("demo");
    tbb::parallel_for(1, options_.frames + 1, [&](int frame) {
      const auto frame_start = std::chrono::steady_clock::now();
      const std::string file = path(fmt::format("plate/street.{:04d}.exr", frame));
      write_plate_exr(file, plate.render(frame), frame);
      progress.frame_done(frame, file, seconds_since(frame_start));
    });
    progress.finish();
    stages_.push_back({"plate",
                       seconds_since(start),
                       {},
                       {describe_files(path("plate/street.####.exr"), options_.frames)}});
  }

  void write_config() {
    const double width_m = kPaneWidthM;
    const double height_m = width_m * res_.height / res_.width;
    const std::string yaml = fmt::format(
        "# Written by `rivulet demo`: the aged-window preset with rain, on a pane of the\n"
        "# plate's shape. Edit it and rerun the commands the demo printed.\n"
        "extends: aged-window\n"
        "seed: {}\n"
        "time: {{ fps: 24, start_frame: 1, preroll_s: 6 }}  # the glass is wet from frame 1\n"
        "pane: {{ width_m: {:.4f}, height_m: {:.4f} }}\n"
        "rain: {{ rate_mm_h: {} }}\n",
        options_.seed, width_m, height_m, options_.rain_mm_h);
    core::write_file_atomically(path("demo.yaml"), yaml);
    stages_.push_back({"config", 0.0, {}, {path("demo.yaml") + "  (aged-window with rain)"}});
  }

  // Runs `rivulet ARGS...` as a child of this executable and records it as a stage.
  // `optional` holds option/value pairs the step can do without (left out, with a note, when
  // this build's command lacks the option).
  void run_rivulet(const std::string& name, std::vector<std::string> args,
                   const std::vector<std::string>& outputs,
                   const std::vector<std::string>& optional = {}) {
    for (std::size_t k = 0; k + 1 < optional.size(); k += 2) {
      if (missing_options(root_, name, {optional[k]}).empty()) {
        args.push_back(optional[k]);
        args.push_back(optional[k + 1]);
      } else {
        say(fmt::format("== {}: this build's `rivulet {}` has no {}; going on without it", name,
                        name, optional[k]));
      }
    }
    std::vector<std::string> argv{"rivulet"};
    if (common_.threads > 0) {
      argv.push_back("--threads");
      argv.push_back(std::to_string(common_.threads));
    }
    if (common_.quiet) argv.push_back("-q");
    for (int v = 0; v < common_.verbosity; ++v) argv.push_back("-v");
    argv.insert(argv.end(), args.begin(), args.end());
    const std::vector<std::string> missing = missing_options(root_, name, args);
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
      say(fmt::format("== {}: skipped, this build's `rivulet {}` lacks {}", name, name, list));
      skipped_.push_back(name);
      return;
    }
    say(fmt::format("== {}: {}", name, shell_quote(argv)));
    const auto start = std::chrono::steady_clock::now();
    const int rc = run_child(self_executable(), argv);
    if (rc != 0) {
      throw Error(fmt::format("demo: step '{}' failed (exit status {}); the command was:\n  {}",
                              name, rc, shell_quote(argv)));
    }
    Stage stage{name, seconds_since(start), argv, {}};
    for (const std::string& o : outputs) {
      if (o.find('#') == std::string::npos && !fs::exists(o)) continue;
      stage.wrote.push_back(describe_files(o, options_.frames));
    }
    stages_.push_back(stage);
  }

  // The AOVs are rendered at half the plate's size: the comp samples them in pane space, drops
  // stay 5-20 AOV pixels wide, and reading them for every comp frame costs a quarter as much.
  std::string aov_resolution() const {
    return fmt::format("{}x{}", std::max(16, res_.width / 2), std::max(16, res_.height / 2));
  }

  // The VDB voxel matches an AOV pixel (0.5 mm at the default size, a quarter of the voxels of
  // the 0.25 mm default of `rivulet sim`), so the level set is as fine as the comp's picture of
  // the water.
  std::string vdb_voxel_mm() const {
    const double aov_pixel_mm = 1e3 * kPaneWidthM / std::max(16, res_.width / 2);
    return fmt::format("{:.2f}", std::clamp(aov_pixel_mm, 0.1, 2.0));
  }

  void run_sim() {
    run_rivulet("sim",
                {"sim", "--config", path("demo.yaml"), "--frames", frames_, "--aov",
                 path("aov/drops.####.exr"), "--resolution", aov_resolution()},
                {path("aov/drops.####.exr"), path("vdb/drops.####.vdb")},
                {"--vdb", path("vdb/drops.####.vdb"), "--voxel-mm", vdb_voxel_mm()});
  }

  void run_comp() {
    run_rivulet(
        "comp",
        {"comp", "--plate", path("plate/street.####.exr"), "--plate-colorspace",
         kStreetPlateColorspace, "--aov", path("aov/drops.####.exr"), "--mode", "refract",
         "--frames", frames_, "--out", path("comp/wet.####.exr"), "--out-colorspace", "ACEScg"},
        {path("comp/wet.####.exr")});
  }

  void run_review() {
    std::vector<std::string> args{"review",
                                  "--in",
                                  path("comp/wet.####.exr"),
                                  "--in-colorspace",
                                  "ACEScg",
                                  "--display",
                                  "sRGB - Display",
                                  "--view",
                                  "ACES 1.0 - SDR Video",
                                  "--out",
                                  path("review/wet.####.jpg"),
                                  "--contact-sheet",
                                  path("review/contact-sheet.png")};
    if (!options_.no_movie && !find_in_path("ffmpeg").empty()) {
      args.push_back("--movie");
      args.push_back(path("review/wet.mp4"));
    }
    run_rivulet(
        "review", args,
        {path("review/wet.####.jpg"), path("review/contact-sheet.png"), path("review/wet.mp4")});
  }

  void report() const {
    double total = 0;
    for (const Stage& s : stages_) total += s.seconds;
    nlohmann::json json{{"command", "demo"},         {"out", out_.string()},
                        {"frames", options_.frames}, {"resolution", options_.resolution},
                        {"total_s", total},          {"skipped", skipped_}};
    for (const Stage& s : stages_) {
      json["stages"].push_back({{"name", s.name},
                                {"seconds", s.seconds},
                                {"wrote", s.wrote},
                                {"command", s.argv.empty() ? "" : shell_quote(s.argv)}});
    }
    write_json_summary(common_, json);
    if (common_.quiet) return;
    std::cout << fmt::format("\nrivulet demo: {} frames at {} in {:.1f} s\n", options_.frames,
                             options_.resolution, total);
    for (const Stage& s : stages_) {
      for (std::size_t k = 0; k < s.wrote.size(); ++k) {
        if (k == 0) {
          std::cout << fmt::format("  {:<7} {:>6.1f} s   {}\n", s.name, s.seconds, s.wrote[k]);
        } else {
          std::cout << fmt::format("  {:<7} {:>6}     {}\n", "", "", s.wrote[k]);
        }
      }
    }
    for (const std::string& s : skipped_) {
      std::cout << fmt::format("  {:<7} skipped (not in this build of rivulet)\n", s);
    }
    std::cout << "\nTo redo each step by hand:\n";
    for (const Stage& s : stages_) {
      if (!s.argv.empty()) std::cout << "  " << shell_quote(s.argv) << "\n";
    }
    std::cout.flush();
  }

  DemoOptions options_;
  const CommonOptions& common_;
  const CLI::App& root_;
  Resolution res_;
  fs::path out_;
  std::string frames_;
  std::vector<Stage> stages_;
  std::vector<std::string> skipped_;
};

void setup_demo(CLI::App& app, CommonOptions& common) {
  auto options = std::make_shared<DemoOptions>();
  CLI::App* cmd = app.add_subcommand(
      "demo",
      "Rain on a window over a night street, end to end: a procedural plate, the aged-window "
      "preset with rain, sim, comp and review; prints the commands it ran");
  cmd->add_option("--out", options->out_dir, "Folder for everything the demo writes")
      ->capture_default_str();
  cmd->add_option("--frames", options->frames, "Number of frames (1 to 10000)")
      ->capture_default_str();
  cmd->add_option("--resolution", options->resolution,
                  "Plate size, WIDTHxHEIGHT (the AOVs are half of it)")
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the plate and the simulation")
      ->capture_default_str();
  cmd->add_option("--rain-mm-h", options->rain_mm_h, "Rain rate in mm/h (0 to 500)")
      ->capture_default_str();
  cmd->add_flag("--no-movie", options->no_movie, "No MP4, even where ffmpeg is installed");
  cmd->callback([options, &common, &app] { DemoRun(*options, common, app).run(); });
}

RIVULET_COMMAND("demo", setup_demo);

}  // namespace
}  // namespace rivulet::cli
