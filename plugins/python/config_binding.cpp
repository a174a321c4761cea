// rivulet.Config (docs/python.md "Configs"): a simulation config loaded from YAML with `set`
// overrides, resolved against the simulation's schema exactly as `rivulet sim --config --set`
// does, with its resolved YAML and hash.
#include <filesystem>

#include <fmt/format.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "loaded_config.h"
#include "rivulet/core/error.h"
#include "rivulet/io/map_loader.h"
#include "rivulet/sim/sim_config.h"

namespace py = pybind11;

namespace rivulet::python {

std::shared_ptr<LoadedConfig> LoadedConfig::load(const std::string& path_or_text,
                                                 const std::vector<std::string>& sets,
                                                 bool from_string, const std::string& name) {
  auto c = std::make_shared<LoadedConfig>();
  c->sets = sets;
  if (from_string) {
    c->source = core::Config::load_string(path_or_text, name);
  } else {
    c->path = path_or_text;
    c->source = core::Config::load_file(path_or_text);
  }
  for (const std::string& s : sets) c->source.apply_set(s);
  c->resolved = sim::sim_schema().resolve(c->source);
  c->params = sim::params_from_config(c->resolved, &c->source);
  c->hash = c->resolved.hash();
  return c;
}

namespace {

std::string relative_to_config(const std::string& config_path, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || config_path.empty()) return path;
  return (std::filesystem::path(config_path).parent_path() / p).string();
}

sim::Map2D load_map_for(const std::string& key, const std::string& config_path,
                        const std::string& path) {
  if (path.empty()) return {};
  return with_context(key, [&] { return io::load_map(relative_to_config(config_path, path)); });
}

// A resolved value as a Python object: numbers, booleans and strings as themselves, maps as
// dicts, lists as lists.
py::object to_python(const core::ConfigNode& node) {
  switch (node.type()) {
    case core::ConfigNode::Type::Map: {
      py::dict d;
      for (const auto& entry : node.entries()) d[py::str(entry.key)] = to_python(entry.value);
      return std::move(d);
    }
    case core::ConfigNode::Type::Sequence: {
      py::list l;
      for (const auto& item : node.items()) l.append(to_python(item));
      return std::move(l);
    }
    case core::ConfigNode::Type::Scalar: {
      const std::string& s = node.text();
      if (!node.plain()) return py::str(s);
      if (s == "true" || s == "false") return py::bool_(s == "true");
      if (const auto i = node.to_integer()) return py::int_(*i);
      if (const auto v = node.to_double()) return py::float_(*v);
      return py::str(s);
    }
    default:
      return py::none();
  }
}

// The value at a dotted key ("pane.tilt_deg"), or null.
const core::ConfigNode* find_key(const core::ConfigNode& root, const std::string& key) {
  const core::ConfigNode* node = &root;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    if (!node->is_map()) return nullptr;
    node = node->find(std::string_view(key).substr(start, dot - start));
    if (node == nullptr || dot == std::string::npos) return node;
    start = dot + 1;
  }
}

}  // namespace

sim::SimMaps LoadedConfig::load_maps() const {
  sim::SimMaps maps;
  maps.affinity = load_map_for("surface.affinity_map", path, params.surface.affinity_map);
  maps.emit_mask = load_map_for("rain.emit_mask", path, params.rain.emit_mask);
  maps.run_mask = load_map_for("surface.run_mask", path, params.surface.run_mask);
  maps.flow = load_map_for("wind.flow_map", path, params.wind.flow_map);
  if (!maps.flow.empty() && maps.flow.channels < 2)
    throw IoError(
        fmt::format("wind.flow_map: {}: has {} channel; a flow map needs 2 (air velocity x, y)",
                    relative_to_config(path, params.wind.flow_map), maps.flow.channels));
  return maps;
}

void bind_config(py::module_& m) {
  using Ptr = std::shared_ptr<LoadedConfig>;
  py::class_<LoadedConfig, Ptr>(m, "Config",
                                "A simulation config, resolved: every key checked and defaults "
                                "filled in, as `rivulet sim --config FILE --set KEY=VALUE` reads "
                                "it. Immutable; with_set() makes a new one.")
      .def(py::init([](const std::string& path, const std::vector<std::string>& set) {
             return LoadedConfig::load(path, set, false, "");
           }),
           py::arg("path"), py::arg("set") = std::vector<std::string>{},
           "Loads the YAML file `path` (following `extends:`), applies the overrides `set` "
           "(each 'key.sub=value', as --set) in order and resolves it. Raises ConfigError.")
      .def_static(
          "from_string",
          [](const std::string& yaml, const std::vector<std::string>& set,
             const std::string& name) { return LoadedConfig::load(yaml, set, true, name); },
          py::arg("yaml"), py::arg("set") = std::vector<std::string>{},
          py::arg("name") = "<string>",
          "Parses YAML text (`name` stands for the file in messages); otherwise as Config().")
      .def(
          "with_set",
          [](const LoadedConfig& c, const std::vector<std::string>& set) {
            std::vector<std::string> all = c.sets;
            all.insert(all.end(), set.begin(), set.end());
            if (c.path.empty())
              throw UsageError("with_set: a config made from a string has no file to reload");
            return LoadedConfig::load(c.path, all, false, "");
          },
          py::arg("set"), "A new Config: this one's file and overrides, then `set`.")
      .def_property_readonly(
          "path", [](const LoadedConfig& c) { return c.path; },
          "The file it was loaded from ('' for from_string).")
      .def_property_readonly(
          "overrides", [](const LoadedConfig& c) { return c.sets; },
          "The set= overrides applied, in order.")
      .def_property_readonly(
          "yaml", [](const LoadedConfig& c) { return c.resolved.to_yaml(); },
          "The resolved config as YAML (keys sorted, defaults included).")
      .def_property_readonly(
          "hash", [](const LoadedConfig& c) { return c.hash; },
          "16 hex digits (FNV-1a 64 of `yaml`): rivulet/configHash of the outputs.")
      .def(
          "to_dict", [](const LoadedConfig& c) { return to_python(c.resolved.tree()); },
          "The resolved config as nested dicts (the --json summary's 'config').")
      .def(
          "__getitem__",
          [](const LoadedConfig& c, const std::string& key) {
            const core::ConfigNode* node = find_key(c.resolved.tree(), key);
            if (node == nullptr) throw py::key_error(key);
            return to_python(*node);
          },
          py::arg("key"), "A resolved value by dotted key, e.g. config['pane.tilt_deg'].")
      .def_property_readonly(
          "start_frame", [](const LoadedConfig& c) { return c.params.time.start_frame; },
          "time.start_frame: the first output frame.")
      .def_property_readonly(
          "fps", [](const LoadedConfig& c) { return c.params.time.fps; }, "time.fps.")
      .def_property_readonly(
          "pane_size_m",
          [](const LoadedConfig& c) {
            return py::make_tuple(c.params.pane.width_m, c.params.pane.height_m);
          },
          "(width, height) of the pane in metres.")
      .def("__repr__", [](const LoadedConfig& c) {
        return fmt::format("<rivulet.Config {} hash={}>", c.path.empty() ? "<string>" : c.path,
                           c.hash);
      });
}

}  // namespace rivulet::python
