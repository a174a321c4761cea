// AOV EXRs back in Python (docs/python.md "AOV files"): rivulet.read_aov reads a file written by
// `rivulet sim --aov` (or Simulation.write_aov) through io/aov_reader.h, with the same checks and
// messages as `rivulet comp`, into numpy arrays and the rivulet/* header attributes.
#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aov_arrays.h"
#include "bindings.h"
#include "rivulet/core/error.h"
#include "rivulet/io/aov_reader.h"

namespace py = pybind11;

namespace rivulet::python {

py::dict aov_planes_to_dict(const field::AovFrame& frame) {
  py::dict out;
  for (std::size_t c = 0; c < field::kAovChannelCount; ++c) {
    const std::vector<float>& plane = frame.planes[c];
    if (plane.empty()) continue;
    py::array_t<float> a(
        {static_cast<py::ssize_t>(frame.height), static_cast<py::ssize_t>(frame.width)});
    std::copy(plane.begin(), plane.end(), a.mutable_data());
    out[py::str(field::kAovChannelNames[c])] = std::move(a);
  }
  return out;
}

namespace {

std::vector<field::AovChannel> channels_named(const std::vector<std::string>& names) {
  std::vector<field::AovChannel> channels;
  for (const std::string& name : names) {
    const auto* begin = field::kAovChannelNames.begin();
    const auto* it = std::find_if(begin, field::kAovChannelNames.end(),
                                  [&](const char* n) { return name == n; });
    if (it == field::kAovChannelNames.end())
      throw UsageError(fmt::format("read_aov: unknown channel '{}' (valid: {})", name,
                                   fmt::join(field::kAovChannelNames, ", ")));
    channels.push_back(static_cast<field::AovChannel>(it - begin));
  }
  return channels;
}

py::dict attributes_of(const io::AovHeader& h) {
  py::dict a;
  a["framesPerSecond"] = h.fps;
  a[io::kAttrFrame] = h.frame;
  a[io::kAttrPaneSize] = py::make_tuple(h.pane_width_m, h.pane_height_m);
  a[io::kAttrDropsSide] = sim::drops_side_name(h.drops_side);
  a[io::kAttrGlassThickness] = h.glass_thickness_m;
  a[io::kAttrVersion] = h.version;
  a[io::kAttrConfigHash] = h.config_hash;
  a[io::kAttrCommandLine] = h.command_line;
  return a;
}

struct PyAovImage {
  py::dict channels;
  py::dict attributes;
  int width = 0, height = 0;
};

}  // namespace

void bind_aov_files(py::module_& m) {
  py::class_<PyAovImage>(m, "AovImage", "An AOV EXR as read by read_aov().")
      .def_readonly("channels", &PyAovImage::channels,
                    "Channel name -> float32 array (height, width), row 0 at the top.")
      .def_readonly("attributes", &PyAovImage::attributes,
                    "framesPerSecond and the rivulet/* attributes (rivulet/paneSize is a "
                    "(width, height) tuple in metres).")
      .def_readonly("width", &PyAovImage::width, "Pixels across (the display window).")
      .def_readonly("height", &PyAovImage::height, "Pixels down.")
      .def("__getitem__",
           [](const PyAovImage& image, const std::string& name) -> py::object {
             if (!image.channels.contains(name)) throw py::key_error(name);
             return image.channels[py::str(name)];
           })
      .def("__repr__", [](const PyAovImage& image) {
        return fmt::format("<rivulet.AovImage {}x{}, {} channels>", image.width, image.height,
                           image.channels.size());
      });

  m.def(
      "read_aov",
      [](const std::string& path, const std::optional<std::vector<std::string>>& channels) {
        const std::vector<field::AovChannel> wanted =
            channels ? channels_named(*channels) : std::vector<field::AovChannel>{};
        io::AovImage image;
        {
          py::gil_scoped_release nogil;
          image = io::read_aov_exr(path, wanted);
        }
        PyAovImage out;
        out.channels = aov_planes_to_dict(image.frame);
        out.attributes = attributes_of(image.header);
        out.width = image.frame.width;
        out.height = image.frame.height;
        return out;
      },
      py::arg("path"), py::arg("channels") = py::none(),
      "Reads an AOV EXR: every channel, or those named in `channels` ('mask.Y', ...). Raises "
      "IoError naming the file and what is missing or damaged.");
}

}  // namespace rivulet::python
