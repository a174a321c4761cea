// Slurm's clients, run without a shell (see slurm.h).
#include "cli/farm/slurm.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "cli/child_process.h"
#include "cli/farm/processes.h"
#include "rivulet/core/error.h"

namespace rivulet::cli::farm {
namespace {

constexpr const char* kClientTimeout_s = "60";
constexpr const char* kDefaultSlurmConf = "/etc/slurm/slurm.conf";

Captured client(std::vector<std::string> argv) {
  argv.insert(argv.begin(), {"timeout", kClientTimeout_s});
  return capture(argv);
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string slurm_conf_text() {
  const char* conf = std::getenv("SLURM_CONF");
  return conf ? fmt::format("SLURM_CONF={}", conf)
              : fmt::format("SLURM_CONF unset, so {}", kDefaultSlurmConf);
}

}  // namespace

bool slurm_installed() {
  return !find_in_path("sbatch").empty();
}

void check_slurm_reachable() {
  if (!slurm_installed()) {
    throw Error(
        "--scheduler slurm: sbatch is not on PATH (install Slurm's clients, Debian's "
        "slurm-client, or use --scheduler local)");
  }
  // A client without a config file retries for a minute before it says so.
  const char* conf = std::getenv("SLURM_CONF");
  const std::string conf_path = conf ? conf : kDefaultSlurmConf;
  if (!std::filesystem::is_regular_file(conf_path)) {
    throw Error(fmt::format(
        "--scheduler slurm: no reachable Slurm: {} does not exist ({}); set SLURM_CONF to the "
        "cluster's slurm.conf, or use --scheduler local",
        conf_path, conf ? "SLURM_CONF" : "SLURM_CONF is unset, and this is Slurm's default"));
  }
  const Captured ping = client({"scontrol", "ping"});
  if (ping.status != 0 || ping.out.find(" is UP") == std::string::npos) {
    throw Error(fmt::format(
        "--scheduler slurm: no reachable Slurm controller ({}): `scontrol ping` said: {}; set "
        "SLURM_CONF to the cluster's slurm.conf, or use --scheduler local",
        slurm_conf_text(), ping.status == 124 ? "nothing (timed out)" : trimmed(ping.out)));
  }
}

std::string array_list(const std::vector<int>& indices) {
  std::string text;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!text.empty()) text += ',';
    text += j == i ? std::to_string(indices[i]) : fmt::format("{}-{}", indices[i], indices[j]);
    i = j + 1;
  }
  return text;
}

std::string submit_stage(const Manifest& m, const Stage& stage, const std::vector<int>& indices,
                         const std::vector<std::string>& after) {
  std::string array = array_list(indices);
  if (m.scheduler.throttle > 0) array += fmt::format("%{}", m.scheduler.throttle);
  std::vector<std::string> argv = {"sbatch", "--parsable", "--array=" + array,
                                   "--kill-on-invalid-dep=yes"};
  if (!after.empty()) argv.push_back(fmt::format("--dependency=afterok:{}", fmt::join(after, ":")));
  argv.push_back(stage.script);
  const Captured r = client(argv);
  std::string id = trimmed(r.out);
  id = id.substr(0, id.find(';'));  // "123;cluster"
  if (r.status != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw Error(fmt::format("submitting the {} stage: `{}` failed (status {}): {}", stage.name,
                            shell_quote(argv), r.status, trimmed(r.out)));
  }
  return id;
}

std::vector<QueuedTask> queued_tasks(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return {};
  // All of the user's queue, filtered here: squeue -j fails as a whole on a job id it has
  // forgotten.
  const Captured r = client({"squeue", "--noheader", "--array", "--format=%A|%F|%K|%T|%r"});
  if (r.status != 0) {
    throw Error(fmt::format("squeue failed (status {}, {}): {}", r.status, slurm_conf_text(),
                            trimmed(r.out)));
  }
  std::vector<QueuedTask> out;
  std::istringstream lines(r.out);
  std::string line;
  while (std::getline(lines, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    std::string part;
    while (std::getline(fields, part, '|')) f.push_back(part);
    if (f.size() < 5) continue;
    if (std::find(job_ids.begin(), job_ids.end(), f[1]) == job_ids.end()) continue;
    QueuedTask t;
    t.job_id = f[1];
    t.index = f[2].find_first_not_of("0123456789") == std::string::npos && !f[2].empty()
                  ? std::stoi(f[2])
                  : -1;
    t.state = f[3];
    t.reason = f[4];
    out.push_back(std::move(t));
  }
  return out;
}

void cancel_jobs(const std::vector<std::string>& job_ids) {
  if (job_ids.empty()) return;
  std::vector<std::string> argv = {"scancel"};
  argv.insert(argv.end(), job_ids.begin(), job_ids.end());
  const Captured r = client(argv);
  if (r.status != 0) {
    throw Error(
        fmt::format("`{}` failed (status {}): {}", shell_quote(argv), r.status, trimmed(r.out)));
  }
}

}  // namespace rivulet::cli::farm
