// The `rivulet` Python module (docs/python.md): the library's simulation, outputs and compositor
// for pipeline scripts and the Blender add-on. One binding file per part (bindings.h).
#include <memory>

#include <fmt/format.h>
#include <oneapi/tbb/global_control.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "rivulet/core/error.h"
#include "rivulet/core/version.h"

namespace py = pybind11;

namespace rivulet::python {

void bind_runtime(py::module_& m) {
  m.attr("__version__") = rivulet::version();
  m.def(
      "version", [] { return std::string(rivulet::version()); },
      "The library's version (rivulet/version of the outputs).");
  m.def(
      "set_threads",
      [](int threads) {
        static std::unique_ptr<tbb::global_control> control;
        if (threads < 0 || threads > 4096)
          throw UsageError(fmt::format("set_threads({}): expected 0..4096", threads));
        control.reset();
        if (threads > 0)
          control = std::make_unique<tbb::global_control>(
              tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
      },
      py::arg("threads"),
      "Worker threads for the rest of the process, as --threads (0: all cores). Results are "
      "bit-identical for any count.");
}

}  // namespace rivulet::python

PYBIND11_MODULE(rivulet, m) {
  m.doc() =
      "rivulet: water on glass for film pipelines. Configs, the droplet simulation, its AOV "
      "EXRs and VDBs, and the compositor, from the same library as the `rivulet` CLI. See "
      "docs/python.md.";
  rivulet::python::bind_errors(m);
  rivulet::python::bind_runtime(m);
  rivulet::python::bind_config(m);
  rivulet::python::bind_simulation(m);
  rivulet::python::bind_aov_files(m);
  rivulet::python::bind_comp(m);
}
