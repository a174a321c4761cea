// `rivulet review`: plates or comp frames through an OCIO display/view into PNG/JPEG/TIFF/DPX
// review images, with optional burn-in, a contact sheet, and an MP4 made by Debian's ffmpeg run
// without a shell (DESIGN.md "Colour", "Compositing" step 8).
#include <unistd.h>
#include <chrono>

#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include <OpenEXR/ImfRationalAttribute.h>
#include <fmt/format.h>

#include "cli/child_process.h"
#include "cli/command.h"
#include "cli/number_checks.h"
#include "rivulet/color/color_system.h"
#include "rivulet/color/primaries.h"
#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"
#include "rivulet/core/frames.h"
#include "rivulet/core/output_check.h"
#include "rivulet/core/progress.h"
#include "rivulet/io/contact_sheet.h"
#include "rivulet/io/plate_sequence.h"
#include "rivulet/io/review_image.h"

namespace rivulet::cli {
namespace {

namespace fs = std::filesystem;

struct ReviewOptions {
  std::string in;
  std::string frames;
  std::string in_colorspace;
  std::string ocio;
  std::string display;
  std::string view;
  std::string out;
  std::string plate_layer;
  std::string plate_view;
  std::string missing_frames = "error";
  bool burn_in = false;
  std::string shot;
  std::string contact_sheet;
  int contact_columns = 4;
  int contact_width = 320;
  std::string movie;
  double fps = 0;
  int bits = 0;
  bool alpha = false;
  bool no_clobber = false;
};

// Frames written for ffmpeg, removed afterwards whatever happens.
class TempFolder {
 public:
  explicit TempFolder(const std::string& beside) {
    const fs::path p(beside);
    path_ = p.parent_path() / fmt::format(".{}.rivulet-frames-{}", p.filename().string(), getpid());
    std::error_code ec;
    fs::remove_all(path_, ec);
    fs::create_directories(path_, ec);
    if (ec) throw IoError(fmt::format("cannot create '{}': {}", path_.string(), ec.message()));
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(std::size_t n) const {
    return (path_ / fmt::format("f.{:06d}.png", n)).string();
  }
  std::string pattern() const { return (path_ / "f.%06d.png").string(); }

 private:
  fs::path path_;
};

double frame_rate(const ReviewOptions& o, const io::Plate& first) {
  if (o.fps > 0) return o.fps;
  if (const auto* a = first.find_attribute("framesPerSecond")) {
    if (const auto* r = dynamic_cast<const Imf::RationalAttribute*>(a->value.get())) {
      if (r->value().d > 0 && r->value().n > 0) return double(r->value());
    }
  }
  return 24.0;
}

// The H.273 tags (ffmpeg's names) of a display: its primaries and transfer, from the words of
// its name (the project's displays and the usual names of others). The P3-D65 display's pure
// 2.6 gamma is tagged SMPTE ST 428-1, the H.273 transfer that is a 2.6 power law.
struct MovieTags {
  std::string primaries, transfer;
};

MovieTags movie_tags(const std::string& display) {
  const auto has = [&](const char* word) { return display.find(word) != std::string::npos; };
  MovieTags tags;
  if (has("2020") || has("2100")) {
    tags.primaries = "bt2020";
  } else if (has("P3")) {
    tags.primaries = has("DCI") ? "smpte431" : "smpte432";
  } else if (has("sRGB") || has("709") || has("1886")) {
    tags.primaries = "bt709";
  }
  if (has("PQ") || has("2084")) {
    tags.transfer = "smpte2084";
  } else if (has("HLG")) {
    tags.transfer = "arib-std-b67";
  } else if (has("2.6") || has("DCI") || has("P3-D65")) {
    tags.transfer = "smpte428";
  } else if (has("sRGB") || has("Display P3")) {
    tags.transfer = "iec61966-2-1";
  } else if (has("1886") || has("709") || has("2020")) {
    tags.transfer = "bt709";
  } else if (has("2.2")) {
    tags.transfer = "gamma22";
  }
  if (tags.primaries.empty() || tags.transfer.empty()) {
    throw UsageError(fmt::format(
        "--movie: cannot tag display '{}' with its primaries and transfer (known: sRGB, "
        "Rec.709/1886, P3-D65 and DCI-P3 (gamma 2.6), Display P3, Rec.2020, Rec.2100 PQ/HLG)",
        display));
  }
  return tags;
}

void make_movie(const ReviewOptions& o, const std::string& ffmpeg, const TempFolder& frames,
                double fps, const std::string& display, const CommonOptions& common) {
  core::AtomicFile movie(o.movie);
  std::vector<std::string> argv = {
      ffmpeg,         "-nostdin",
      "-hide_banner", "-loglevel",
      "error",        "-y",
      "-framerate",   fmt::format("{}", fps),
      "-i",           frames.pattern(),
      "-c:v",         "libx264",
      "-pix_fmt",     "yuv420p",
      "-vf",          "scale=trunc(iw/2)*2:trunc(ih/2)*2:out_color_matrix=bt709",
      "-colorspace",  "bt709"};
  const MovieTags tags = movie_tags(display);
  argv.insert(argv.end(), {"-color_primaries", tags.primaries, "-color_trc", tags.transfer});
  argv.insert(argv.end(), {"-movflags", "+faststart", movie.temp_path()});
  if (common.verbosity > 0) std::cerr << "rivulet: " << shell_quote(argv) << "\n";
  const int status = run_child(ffmpeg, argv);
  if (status != 0) {
    throw IoError(fmt::format("--movie '{}': ffmpeg failed with status {} (command: {})", o.movie,
                              status, shell_quote(argv)));
  }
  movie.commit();
}

// The colour spaces of a review: the input's, and the display/view it goes through.
struct ReviewColors {
  std::string in_space, display, view;
};

ReviewColors review_colors(const ReviewOptions& o, const color::ColorSystem& colors) {
  ReviewColors c;
  c.in_space = o.in_colorspace.empty() ? colors.scene_linear() : o.in_colorspace;
  colors.require_colorspace(c.in_space);
  c.display = o.display.empty() ? colors.default_display() : o.display;
  c.view = o.view.empty() ? colors.default_view(c.display) : o.view;
  colors.require_display_view(c.display, c.view);
  return c;
}

// The output of each frame (none without --out), and ffmpeg's path when --movie is given: every
// output checked (core/output_check.h) and the tools needed found, before the first frame.
struct ReviewOutputs {
  std::vector<std::string> frames;
  std::string ffmpeg;
};

ReviewOutputs plan_review_outputs(const ReviewOptions& o, const io::PlateSequence& sequence,
                                  const CommonOptions& common) {
  const std::vector<int>& frames = sequence.frames();
  core::RunFiles files;
  ReviewOutputs outputs;
  for (int f : frames) files.input("--in", sequence.path_of(f));
  files.input("--ocio", o.ocio);
  if (!o.out.empty()) {
    io::check_review_format(o.out);
    io::check_review_bits(o.out, o.bits);
    const core::FramePattern out = core::output_pattern("--out", o.out, frames.size());
    for (int frame : frames) outputs.frames.push_back(out.expand(frame));
    files.output("--out", out, frames);
  }
  if (!o.contact_sheet.empty()) io::check_review_format(o.contact_sheet);
  files.output("--contact-sheet", o.contact_sheet);
  if (!o.movie.empty()) {
    outputs.ffmpeg = find_in_path("ffmpeg");
    if (outputs.ffmpeg.empty()) {
      throw Error(fmt::format(
          "--movie '{}' needs ffmpeg, which is not on PATH (install Debian's ffmpeg package)",
          o.movie));
    }
  }
  files.output("--movie", o.movie);
  files.output("--json", common.json_path);
  files.check({o.no_clobber});
  if ((o.burn_in || !o.shot.empty()) && io::burn_in_font().empty()) {
    throw UsageError("--burn-in needs a font: install Debian's fonts-dejavu-core");
  }
  return outputs;
}

// Warnings of a review, each said once (on stderr unless -q) and kept for the JSON summary.
class ReviewWarnings {
 public:
  explicit ReviewWarnings(bool quiet) : quiet_(quiet) {}
  void operator()(const std::string& text) {
    if (!said_.insert(text).second) return;
    list_.push_back(text);
    if (!quiet_) std::cerr << "rivulet WARNING: " << text << "\n";
  }
  const std::vector<std::string>& list() const { return list_; }

 private:
  bool quiet_;
  std::set<std::string> said_;
  std::vector<std::string> list_;
};

// What reading a plate frame did that the user should hear about: a stand-in for a missing
// frame, NaN/Inf replaced, chromaticities that disagree with the input colour space.
void warn_about_plate(const io::Plate& plate, io::PlateSource source, const std::string& path,
                      const color::ColorSystem& colors, const std::string& in_space,
                      ReviewWarnings& warn) {
  if (source != io::PlateSource::File) {
    warn(fmt::format("plate frame {} is missing ('{}'); {} in its place", plate.frame, path,
                     source == io::PlateSource::Held ? "held the nearest frame" : "black"));
  }
  if (plate.nonfinite_replaced > 0) {
    warn(fmt::format("plate '{}': replaced {} NaN/Inf values", plate.path,
                     plate.nonfinite_replaced));
  }
  if (plate.chromaticities) {
    const auto& c = *plate.chromaticities;
    const color::Chromaticities declared{{c[0], c[1]}, {c[2], c[3]}, {c[4], c[5]}, {c[6], c[7]}};
    if (auto mismatch = color::chromaticities_mismatch(colors, in_space, declared)) {
      warn(fmt::format("plate '{}': {}", plate.path, *mismatch));
    }
  }
}

// One plate frame through the display/view, with the burn-in when asked for.
io::RgbaImage review_image(const ReviewOptions& o, const io::Plate& plate,
                           const color::ColorSystem& colors, const ReviewColors& c) {
  io::RgbaImage image = io::display_window_image(plate);
  colors.display_view(image.rgba.data(), image.width, image.height, 4, c.in_space, c.display,
                      c.view);
  if (o.burn_in || !o.shot.empty()) {
    const std::string label = o.shot.empty() ? fmt::format("frame {}", plate.frame)
                                             : fmt::format("{}   frame {}", o.shot, plate.frame);
    io::burn_in(image, {label, fmt::format("{} / {}", c.display, c.view)});
  }
  return image;
}

void run_review(const ReviewOptions& o, const CommonOptions& common) {
  if (o.out.empty() && o.contact_sheet.empty() && o.movie.empty()) {
    throw UsageError("review: nothing to write; give --out, --contact-sheet or --movie");
  }
  const auto colors =
      color::ColorSystem::load(o.ocio.empty() ? std::nullopt : std::optional<std::string>(o.ocio));
  const ReviewColors c = review_colors(o, colors);
  if (!o.movie.empty()) movie_tags(c.display);  // an untaggable display is refused up front
  io::PlateSequenceOptions seq_options;
  seq_options.read.selection = {o.plate_layer, o.plate_view, ""};
  seq_options.missing = io::parse_missing_frames(o.missing_frames);
  const io::PlateSequence sequence(
      o.in, o.frames.empty() ? std::vector<int>{} : core::parse_frame_list(o.frames), seq_options);
  const auto& frames = sequence.frames();
  const ReviewOutputs outputs = plan_review_outputs(o, sequence, common);

  std::optional<TempFolder> movie_frames;
  if (!o.movie.empty()) movie_frames.emplace(o.movie);
  io::ContactSheet sheet(o.contact_columns, o.contact_width);
  ReviewWarnings warn(common.quiet);
  long nonfinite = 0;
  double fps = 24.0;
  core::Progress progress("frame", static_cast<int>(frames.size()), common.quiet);
  progress.set_command("review");
  for (std::size_t n = 0; n < frames.size(); ++n) {
    const int frame = frames[n];
    const auto start = std::chrono::steady_clock::now();
    io::PlateSource source = io::PlateSource::File;
    const io::Plate plate = sequence.read(frame, &source);
    if (n == 0) fps = frame_rate(o, plate);
    nonfinite += plate.nonfinite_replaced;
    warn_about_plate(plate, source, sequence.path_of(frame), colors, c.in_space, warn);
    const io::RgbaImage image = review_image(o, plate, colors, c);
    io::ReviewImageOptions write_options;
    write_options.bits = o.bits;
    write_options.alpha = o.alpha;
    write_options.colorspace = c.display;
    write_options.description = common.command_line;
    write_options.metadata = plate.metadata;
    if (!outputs.frames.empty()) io::write_review_image(outputs.frames[n], image, write_options);
    if (movie_frames) {
      io::ReviewImageOptions png;
      png.bits = 8;
      png.png_compression_level = 1;  // read once by ffmpeg, then removed
      io::write_review_image(movie_frames->file(n), image, png);
    }
    if (!o.contact_sheet.empty()) sheet.add(image, fmt::format("{}", frame));
    if (common.verbosity > 0) {
      progress.note(fmt::format("frame {}: {} ({}x{}, {}) through {} / {}", frame,
                                sequence.path_of(frame), plate.data_window.width(),
                                plate.data_window.height(), c.in_space, c.display, c.view));
    }
    progress.frame_done(
        frame,
        !outputs.frames.empty() ? outputs.frames[n]
        : movie_frames          ? o.movie
                                : o.contact_sheet,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  progress.finish();
  if (!o.contact_sheet.empty()) {
    io::ReviewImageOptions sheet_options;
    sheet_options.colorspace = c.display;
    sheet_options.description = common.command_line;
    io::write_review_image(o.contact_sheet, sheet.compose(), sheet_options);
  }
  if (movie_frames) make_movie(o, outputs.ffmpeg, *movie_frames, fps, c.display, common);

  nlohmann::json summary = {{"command", "review"},
                            {"in", o.in},
                            {"in_colorspace", c.in_space},
                            {"ocio", colors.config().path},
                            {"display", c.display},
                            {"view", c.view},
                            {"frames", frames},
                            {"outputs", outputs.frames},
                            {"nonfinite_replaced", nonfinite},
                            {"warnings", warn.list()}};
  if (!o.contact_sheet.empty()) summary["contact_sheet"] = o.contact_sheet;
  if (!o.movie.empty()) summary["movie"] = o.movie;
  write_json_summary(common, summary);
  if (!common.quiet) {
    std::cerr << fmt::format("rivulet review: {} frame(s) through '{}' / '{}' from '{}'\n",
                             frames.size(), c.display, c.view, c.in_space);
  }
}

void setup_review(CLI::App& app, CommonOptions& common) {
  auto options = std::make_shared<ReviewOptions>();
  CLI::App* cmd = app.add_subcommand(
      "review", "Plates or comp frames through an OCIO display/view into review images");
  cmd->add_option("--in", options->in, "Input: a sequence (comp.####.exr, %04d, @) or one file")
      ->required();
  cmd->add_option("--frames", options->frames,
                  "Frames to read, oiiotool grammar (1-100, 1-100x2, 1,5,10-20); default: "
                  "every frame on disk");
  cmd->add_option("--in-colorspace", options->in_colorspace,
                  "Colour space of the input (default: the config's scene_linear role)");
  cmd->add_option("--ocio", options->ocio, "OCIO config (default: $OCIO, else the project's)");
  cmd->add_option("--display", options->display, "OCIO display (default: the config's first)");
  cmd->add_option("--view", options->view, "OCIO view (default: the display's first)");
  cmd->add_option("--out", options->out,
                  "Output images (review.####.jpg): .png .jpg .tif .dpx, written atomically");
  cmd->add_option("--plate-layer", options->plate_layer, "EXR layer to read (default: RGBA)");
  cmd->add_option("--plate-view", options->plate_view,
                  "View of a multi-view EXR (default: the default view)");
  cmd->add_option("--missing-frames", options->missing_frames,
                  "A missing input frame is an error, or black, or holds the nearest earlier")
      ->check(CLI::IsMember({"error", "black", "hold"}));
  cmd->add_flag("--burn-in", options->burn_in,
                "Burn the shot, frame number and display / view into each image");
  cmd->add_option("--shot", options->shot, "Shot name to burn in (implies --burn-in)");
  cmd->add_option("--contact-sheet", options->contact_sheet, "Also write a contact sheet image");
  cmd->add_option("--contact-columns", options->contact_columns, "Thumbnails per row")
      ->check(CLI::Range(1, 64));
  cmd->add_option("--contact-width", options->contact_width, "Thumbnail width in pixels")
      ->check(CLI::Range(16, 4096));
  cmd->add_option("--movie", options->movie, "Also write an H.264 MP4 (needs ffmpeg)");
  cmd->add_option("--fps", options->fps,
                  "Movie frame rate (default: the plate's framesPerSecond, else 24)")
      ->check(positive_number());
  cmd->add_option("--bits", options->bits, "Bits per channel: 8, 10 (DPX), 16 (default: format's)")
      ->check(CLI::IsMember({8, 10, 16}));
  cmd->add_flag("--alpha", options->alpha, "Keep alpha in PNG/TIFF/DPX outputs");
  cmd->add_flag("--no-clobber", options->no_clobber, "Refuse to overwrite existing outputs");
  cmd->callback([options, &common] { run_review(*options, common); });
}

}  // namespace

RIVULET_COMMAND("review", setup_review);

}  // namespace rivulet::cli
