// The manifest JSON of a job folder, written and read with nlohmann-json (docs/farm.md
// "The manifest").
#include "cli/farm/manifest.h"

#include <fstream>

#include <fmt/format.h>

#include "rivulet/core/error.h"

namespace rivulet::cli::farm {

const Stage& Manifest::stage(const std::string& name) const {
  for (const Stage& s : stages) {
    if (s.name == name) return s;
  }
  throw UsageError(fmt::format("{}: no stage '{}'", job_dir, name));
}

const Task& Manifest::task(const std::string& id) const {
  std::vector<std::string> ids;
  for (const Stage& s : stages) {
    for (const Task& t : s.tasks) {
      if (t.id == id) return t;
      ids.push_back(t.id);
    }
  }
  throw UsageError(fmt::format("{}: no task '{}' (tasks: {})", manifest_path(job_dir), id,
                               fmt::join(ids, ", ")));
}

nlohmann::json to_json(const Manifest& m) {
  nlohmann::json stages = nlohmann::json::array();
  for (const Stage& s : m.stages) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const Task& t : s.tasks) {
      nlohmann::json outputs = nlohmann::json::array();
      for (const TaskOutput& o : t.outputs) {
        outputs.push_back({{"path", o.path}, {"kind", o.kind}, {"frame", o.frame}});
      }
      tasks.push_back({{"id", t.id},
                       {"index", t.index},
                       {"frames", {t.first_frame, t.last_frame}},
                       {"command", t.command},
                       {"run", {m.rivulet, "farm", "task", m.job_dir, t.id}},
                       {"log", t.log},
                       {"outputs", outputs}});
    }
    stages.push_back(
        {{"name", s.name}, {"after", s.after}, {"script", s.script}, {"tasks", tasks}});
  }
  const SchedulerOptions& o = m.scheduler;
  return {{"format", "rivulet-farm-manifest"},
          {"version", Manifest::kVersion},
          {"jobDir", m.job_dir},
          {"rivulet", m.rivulet},
          {"shot", {{"name", m.shot_name}, {"file", m.shot_file}, {"configHash", m.config_hash}}},
          {"frames", {m.first_frame, m.last_frame}},
          {"chunk", m.chunk},
          {"scheduler",
           {{"partition", o.partition},
            {"account", o.account},
            {"time", o.time},
            {"mem", o.mem},
            {"cpusPerTask", o.cpus_per_task},
            {"throttle", o.throttle},
            {"retries", o.retries}}},
          {"stages", stages}};
}

Manifest manifest_from_json(const nlohmann::json& j, const std::string& where) {
  try {
    if (j.at("format") != "rivulet-farm-manifest" || j.at("version") != Manifest::kVersion) {
      throw IoError(
          fmt::format("{}: not a rivulet farm manifest of version {}", where, Manifest::kVersion));
    }
    Manifest m;
    m.job_dir = j.at("jobDir");
    m.rivulet = j.at("rivulet");
    m.shot_name = j.at("shot").at("name");
    m.shot_file = j.at("shot").at("file");
    m.config_hash = j.at("shot").at("configHash");
    m.first_frame = j.at("frames").at(0);
    m.last_frame = j.at("frames").at(1);
    m.chunk = j.at("chunk");
    const nlohmann::json& o = j.at("scheduler");
    m.scheduler = {o.at("partition"),   o.at("account"),  o.at("time"),   o.at("mem"),
                   o.at("cpusPerTask"), o.at("throttle"), o.at("retries")};
    for (const nlohmann::json& js : j.at("stages")) {
      Stage s{js.at("name"), js.at("after"), js.at("script"), {}};
      for (const nlohmann::json& jt : js.at("tasks")) {
        Task t;
        t.id = jt.at("id");
        t.index = jt.at("index");
        t.first_frame = jt.at("frames").at(0);
        t.last_frame = jt.at("frames").at(1);
        t.command = jt.at("command").get<std::vector<std::string>>();
        t.log = jt.at("log");
        for (const nlohmann::json& jo : jt.at("outputs")) {
          t.outputs.push_back({jo.at("path"), jo.at("kind"), jo.at("frame")});
        }
        s.tasks.push_back(std::move(t));
      }
      m.stages.push_back(std::move(s));
    }
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: not a valid farm manifest: {}", where, e.what()));
  }
}

std::string manifest_path(const std::string& job_dir) {
  return job_dir + "/manifest.json";
}

Manifest read_manifest(const std::string& job_dir) {
  const std::string path = manifest_path(job_dir);
  std::ifstream in(path);
  if (!in) {
    throw IoError(
        fmt::format("{}: no farm manifest here (not a job folder of `rivulet farm "
                    "submit`?)",
                    path));
  }
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: not valid JSON: {}", path, e.what()));
  }
  return manifest_from_json(j, path);
}

}  // namespace rivulet::cli::farm
