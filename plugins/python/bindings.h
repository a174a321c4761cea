/// @file bindings.h
/// @brief The parts of the `rivulet` Python module (docs/python.md), one file each: the exception
/// family, configs, the simulation, AOV files and the compositor. module.cpp calls them in order.
#pragma once

#include <pybind11/pybind11.h>

namespace rivulet::python {

/// rivulet.Error and its subclasses, and the translation of rivulet::Error into them.
void bind_errors(pybind11::module_& m);
/// rivulet.Config: load, --set overrides, resolved YAML and hash.
void bind_config(pybind11::module_& m);
/// rivulet.Simulation: step, seek, checkpoints, drops, AOVs and VDBs of the current frame.
void bind_simulation(pybind11::module_& m);
/// rivulet.read_aov and rivulet.AovImage: AOV EXRs back as numpy arrays and attributes.
void bind_aov_files(pybind11::module_& m);
/// rivulet.comp: `rivulet comp` with its options as keyword arguments.
void bind_comp(pybind11::module_& m);
/// rivulet.version, rivulet.set_threads.
void bind_runtime(pybind11::module_& m);

}  // namespace rivulet::python
