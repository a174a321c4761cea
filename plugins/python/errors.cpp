// The module's exception family (docs/python.md "Errors"): rivulet::Error and its subclasses
// (core/error.h) become rivulet.Error and its subclasses, with the CLI's messages. A config
// error also carries the file, line and column its message starts with.
#include <regex>
#include <string>

#include <pybind11/pybind11.h>

#include "bindings.h"
#include "rivulet/core/error.h"

namespace py = pybind11;

namespace rivulet::python {
namespace {

struct ErrorTypes {
  PyObject* error = nullptr;
  PyObject* config = nullptr;
  PyObject* value = nullptr;
  PyObject* frame = nullptr;
  PyObject* io = nullptr;
  PyObject* color = nullptr;
  PyObject* usage = nullptr;
};
ErrorTypes types;

PyObject* new_type(py::module_& m, const char* name, const char* doc, py::tuple bases) {
  const std::string qualified = std::string("rivulet.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module keeps the reference for the process
  return type;
}

// "c.yaml:3:14: unknown key ..." -> file, line, column; None for each when the message names no
// location (a --set override, an unreadable file).
void raise_config_error(const ConfigError& e) {
  static const std::regex located(R"(^(.+?):(\d+):(\d+): )");
  py::object instance = py::reinterpret_borrow<py::object>(types.config)(e.what());
  std::cmatch match;
  if (std::regex_search(e.what(), match, located)) {
    instance.attr("file") = match[1].str();
    instance.attr("line") = std::stoi(match[2].str());
    instance.attr("column") = std::stoi(match[3].str());
  } else {
    instance.attr("file") = py::none();
    instance.attr("line") = py::none();
    instance.attr("column") = py::none();
  }
  PyErr_SetObject(types.config, instance.ptr());
}

}  // namespace

void bind_errors(py::module_& m) {
  const py::handle exception(PyExc_Exception);
  types.error = new_type(m, "Error",
                         "Base of every error rivulet reports; str() is the message the CLI "
                         "prints after 'rivulet ERROR:'.",
                         py::make_tuple(exception));
  const py::handle error(types.error);
  types.config = new_type(m, "ConfigError",
                          "A config file or a set= override is wrong. Attributes file, line and "
                          "column locate the value (None when the message names no location).",
                          py::make_tuple(error));
  types.value =
      new_type(m, "ValueError", "A value is outside what is allowed (also a builtins.ValueError).",
               py::make_tuple(error, py::handle(PyExc_ValueError)));
  types.frame =
      new_type(m, "FrameError", "A frame list or pattern is malformed, or a frame is missing.",
               py::make_tuple(error));
  types.io =
      new_type(m, "IoError", "A file cannot be read or written, or is damaged (also an OSError).",
               py::make_tuple(error, py::handle(PyExc_OSError)));
  types.color = new_type(m, "ColorError",
                         "Colour management: an unknown colour space, display or view, or a bad "
                         "OCIO config.",
                         py::make_tuple(error));
  types.usage = new_type(
      m, "UsageError", "An argument is wrong (the CLI's usage errors; also a builtins.ValueError).",
      py::make_tuple(error, py::handle(PyExc_ValueError)));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      raise_config_error(e);
    } catch (const ValueError& e) {
      PyErr_SetString(types.value, e.what());
    } catch (const FrameError& e) {
      PyErr_SetString(types.frame, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(types.io, e.what());
    } catch (const ColorError& e) {
      PyErr_SetString(types.color, e.what());
    } catch (const UsageError& e) {
      PyErr_SetString(types.usage, e.what());
    } catch (const Error& e) {
      PyErr_SetString(types.error, e.what());
    }
  });
}

}  // namespace rivulet::python
