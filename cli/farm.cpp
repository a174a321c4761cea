// `rivulet farm`: a shot as a job graph on Slurm or on this machine (docs/farm.md): `plan` prints
// the graph, `submit` writes the job folder and hands it to the scheduler, `status` reads the
// queue, the manifest and the logs, `resume` completes a shot whose tasks failed or were
// cancelled; `task` is what each task's batch script runs.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "cli/child_process.h"
#include "cli/command.h"
#include "cli/farm/farm_status.h"
#include "cli/farm/job_graph.h"
#include "cli/farm/local_scheduler.h"
#include "cli/farm/output_check.h"
#include "cli/farm/slurm.h"
#include "cli/farm/submissions.h"
#include "cli/farm/task_runner.h"
#include "rivulet/core/error.h"

namespace rivulet::cli {
namespace {

using farm::Manifest;
using Selection = std::map<std::string, std::vector<int>>;

struct FarmOptions {
  std::string shot;
  std::vector<std::string> sets;
  std::string job_dir;
  std::string scheduler;  ///< slurm | local | "" (slurm when sbatch is on PATH)
  int workers = 0;        ///< local: 0 = the cores / 2, at least 1
  std::optional<int> chunk, throttle, retries, cpus_per_task;
  std::optional<std::string> partition, account, time, mem;
  std::string task;
};

farm::Shot load(const FarmOptions& o) {
  farm::Shot shot = farm::load_shot(o.shot, o.sets);
  if (o.chunk) {
    if (*o.chunk < 1) throw UsageError(fmt::format("--chunk {} must be at least 1", *o.chunk));
    shot.chunk = *o.chunk;
  }
  farm::SchedulerOptions& s = shot.scheduler;
  if (o.throttle) s.throttle = *o.throttle;
  if (o.retries) s.retries = *o.retries;
  if (o.cpus_per_task) s.cpus_per_task = *o.cpus_per_task;
  if (o.partition) s.partition = *o.partition;
  if (o.account) s.account = *o.account;
  if (o.time) s.time = *o.time;
  if (o.mem) s.mem = *o.mem;
  return shot;
}

std::string job_dir_of(const FarmOptions& o, const farm::Shot& shot) {
  return o.job_dir.empty() ? shot.name + ".farm" : o.job_dir;
}

int workers_of(const FarmOptions& o) {
  if (o.workers > 0) return o.workers;
  return std::max(1u, std::thread::hardware_concurrency() / 2);
}

std::string scheduler_of(const FarmOptions& o, const CommonOptions& common) {
  if (!o.scheduler.empty()) {
    if (o.scheduler == "slurm") farm::check_slurm_reachable();
    return o.scheduler;
  }
  if (!farm::slurm_installed()) {
    if (!common.quiet) {
      fmt::print(stderr,
                 "rivulet farm: sbatch is not on PATH: running the shot on this machine "
                 "(--scheduler local, {} workers)\n",
                 workers_of(o));
    }
    return "local";
  }
  farm::check_slurm_reachable();
  return "slurm";
}

Selection all_tasks(const Manifest& m) {
  Selection s;
  for (const farm::Stage& stage : m.stages) {
    for (const farm::Task& t : stage.tasks) s[stage.name].push_back(t.index);
  }
  return s;
}

// Submits `selection` to Slurm, each stage after the stages it follows that are submitted too.
std::vector<farm::Submission> submit_slurm(const Manifest& m, const Selection& selection) {
  std::vector<farm::Submission> subs;
  std::map<std::string, std::string> job_of;
  for (const farm::Stage& stage : m.stages) {
    const auto it = selection.find(stage.name);
    if (it == selection.end() || it->second.empty()) continue;
    std::vector<std::string> after;
    for (const std::string& a : stage.after) {
      if (job_of.count(a)) after.push_back(job_of[a]);
    }
    const std::string id = farm::submit_stage(m, stage, it->second, after);
    job_of[stage.name] = id;
    subs.push_back({"slurm", stage.name, id, it->second});
    // Recorded at once, so that a failure in a later stage leaves the earlier ones findable.
    farm::append_submissions(m.job_dir, {subs.back()});
  }
  return subs;
}

// Runs or submits `selection`; prints what happened. Throws when a local task failed.
void dispatch(const Manifest& m, const Selection& selection, const std::string& scheduler,
              const FarmOptions& o, const CommonOptions& common, nlohmann::json& summary) {
  if (scheduler == "slurm") {
    const auto subs = submit_slurm(m, selection);
    nlohmann::json jobs = nlohmann::json::object();
    for (const farm::Submission& s : subs) {
      jobs[s.stage] = s.job_id;
      if (!common.quiet) {
        fmt::print("rivulet farm: {} submitted as job {} (array {})\n", s.stage, s.job_id,
                   farm::array_list(s.indices));
      }
    }
    summary["jobs"] = jobs;
    return;
  }
  std::vector<farm::Submission> subs;
  for (const auto& [stage, indices] : selection) {
    subs.push_back({"local", stage, std::to_string(::getpid()), indices});
  }
  farm::append_submissions(m.job_dir, subs);
  const std::vector<std::string> failed =
      farm::run_local(m, selection, workers_of(o), common.quiet);
  summary["failed"] = failed;
  if (!failed.empty()) {
    throw Error(
        fmt::format("{} task(s) of {} did not complete: {} (logs in {}/logs; `rivulet "
                    "farm resume {}` reruns them)",
                    failed.size(), m.shot_name, fmt::join(failed, ", "), m.job_dir, m.job_dir));
  }
}

void run_plan(const FarmOptions& o, const CommonOptions& common) {
  const farm::Shot shot = load(o);
  const Manifest m = farm::make_job_graph(shot, job_dir_of(o, shot), self_executable());
  fmt::print("{}", farm::describe_job_graph(m));
  write_json_summary(common, farm::to_json(m));
}

void run_submit(const FarmOptions& o, const CommonOptions& common) {
  const farm::Shot shot = load(o);
  const std::string scheduler = scheduler_of(o, common);
  const Manifest m = farm::make_job_graph(shot, job_dir_of(o, shot), self_executable());
  farm::write_job_folder(m);
  if (common.verbosity > 0) fmt::print("{}", farm::describe_job_graph(m));
  nlohmann::json summary = {
      {"command", "farm submit"}, {"scheduler", scheduler}, {"jobDir", m.job_dir}};
  dispatch(m, all_tasks(m), scheduler, o, common, summary);
  write_json_summary(common, summary);
}

std::vector<std::string> job_ids(const std::vector<farm::Submission>& subs) {
  std::vector<std::string> ids;
  for (const farm::Submission& s : subs) {
    if (s.scheduler == "slurm") ids.push_back(s.job_id);
  }
  return ids;
}

void run_status(const FarmOptions& o, const CommonOptions& common) {
  const Manifest m = farm::read_manifest(o.job_dir);
  const auto subs = farm::read_submissions(m.job_dir);
  const auto queue = farm::queued_tasks(job_ids(subs));
  const auto stages =
      farm::farm_status(m, subs, queue, farm::running_local_submitter(m.job_dir) != 0);
  fmt::print("{}", farm::format_status(m, stages));
  write_json_summary(common, {{"command", "farm status"}, {"stages", farm::status_json(stages)}});
}

void run_resume(const FarmOptions& o, const CommonOptions& common) {
  const Manifest m = farm::read_manifest(o.job_dir);
  const auto subs = farm::read_submissions(m.job_dir);
  const bool slurm = !subs.empty() && subs.back().scheduler == "slurm";
  if (const int pid = farm::running_local_submitter(m.job_dir)) {
    throw UsageError(
        fmt::format("{}: rivulet farm (pid {}) is still running this job folder", m.job_dir, pid));
  }
  if (slurm) {
    farm::check_slurm_reachable();
    std::vector<std::string> pending;
    for (const farm::QueuedTask& q : farm::queued_tasks(job_ids(subs))) {
      if (q.state != "PENDING") {
        throw UsageError(
            fmt::format("{}: job {}_{} is {}; wait for it to end (or scancel it) "
                        "before resuming",
                        m.job_dir, q.job_id, q.index, q.state));
      }
      if (std::find(pending.begin(), pending.end(), q.job_id) == pending.end()) {
        pending.push_back(q.job_id);
      }
    }
    if (!pending.empty() && !common.quiet) {
      fmt::print("rivulet farm: cancelling pending job(s) {}\n", fmt::join(pending, ", "));
    }
    farm::cancel_jobs(pending);
  }
  Selection redo;
  int count = 0;
  for (const farm::Stage& stage : m.stages) {
    for (const farm::Task& t : stage.tasks) {
      if (!farm::task_outputs_valid(t, m.config_hash)) {
        redo[stage.name].push_back(t.index);
        ++count;
      }
    }
  }
  nlohmann::json summary = {{"command", "farm resume"}, {"jobDir", m.job_dir}, {"tasks", count}};
  if (count == 0) {
    if (!common.quiet) fmt::print("rivulet farm: nothing to resume: every output is valid\n");
    write_json_summary(common, summary);
    return;
  }
  if (!common.quiet) {
    for (const farm::Stage& stage : m.stages) {
      if (!redo.count(stage.name)) continue;
      fmt::print("rivulet farm: rerunning {} task(s) {}\n", stage.name,
                 farm::array_list(redo[stage.name]));
    }
  }
  dispatch(m, redo, slurm ? "slurm" : "local", o, common, summary);
  write_json_summary(common, summary);
}

void add_shot_options(CLI::App& cmd, FarmOptions& o) {
  cmd.add_option("SHOT", o.shot, "Shot description (YAML, docs/farm.md)")->required();
  cmd.add_option("--set", o.sets, "Override a shot key: key.sub=value (repeatable)");
  cmd.add_option("--job-dir", o.job_dir, "Job folder (default: NAME.farm)");
  cmd.add_option("--chunk", o.chunk, "Frames per array task (default: farm.chunk, 8)");
}

void add_scheduler_options(CLI::App& cmd, FarmOptions& o) {
  cmd.add_option("--scheduler", o.scheduler, "slurm | local (default: slurm if sbatch is found)")
      ->check(CLI::IsMember({"slurm", "local"}));
  cmd.add_option("--workers", o.workers, "local: tasks at once (default: half the cores)")
      ->check(CLI::Range(1, 4096));
  cmd.add_option("--partition", o.partition, "sbatch --partition");
  cmd.add_option("--account", o.account, "sbatch --account");
  cmd.add_option("--time", o.time, "sbatch --time (per task)");
  cmd.add_option("--mem", o.mem, "sbatch --mem (per task)");
  cmd.add_option("--cpus-per-task", o.cpus_per_task, "sbatch --cpus-per-task, and --threads")
      ->check(CLI::Range(1, 4096));
  cmd.add_option("--throttle", o.throttle, "Array tasks of a stage at once (sbatch --array %N)")
      ->check(CLI::Range(0, 100000));
  cmd.add_option("--retries", o.retries, "Attempts of a task inside its script (default 3)")
      ->check(CLI::Range(1, 100));
}

void setup_farm(CLI::App& app, CommonOptions& common) {
  auto o = std::make_shared<FarmOptions>();
  CLI::App* farm_cmd = app.add_subcommand(
      "farm", "A shot as a job graph on Slurm or this machine: plan, submit, status, resume");
  farm_cmd->require_subcommand(1);
  CLI::App* plan = farm_cmd->add_subcommand("plan", "Print the job graph of a shot");
  add_shot_options(*plan, *o);
  plan->callback([o, &common] { run_plan(*o, common); });
  CLI::App* submit =
      farm_cmd->add_subcommand("submit", "Write the job folder and submit (or run) the shot");
  add_shot_options(*submit, *o);
  add_scheduler_options(*submit, *o);
  submit->callback([o, &common] { run_submit(*o, common); });
  CLI::App* status = farm_cmd->add_subcommand("status", "Frames done, failed, running per stage");
  status->add_option("JOBDIR", o->job_dir, "Job folder of `rivulet farm submit`")->required();
  status->callback([o, &common] { run_status(*o, common); });
  CLI::App* resume = farm_cmd->add_subcommand(
      "resume", "Cancel what a failure left pending; rerun the tasks whose outputs are not valid");
  resume->add_option("JOBDIR", o->job_dir, "Job folder of `rivulet farm submit`")->required();
  resume->add_option("--workers", o->workers, "local: tasks at once (default: half the cores)")
      ->check(CLI::Range(1, 4096));
  resume->callback([o, &common] { run_resume(*o, common); });
  CLI::App* task = farm_cmd->add_subcommand(
      "task", "Run one task of a job folder and check its outputs (what the batch scripts run)");
  task->add_option("JOBDIR", o->job_dir, "Job folder")->required();
  task->add_option("TASK", o->task, "Task id, e.g. outputs.3")->required();
  task->callback([o] { farm::run_task(farm::read_manifest(o->job_dir), o->task); });
}

}  // namespace

RIVULET_COMMAND("farm", setup_farm);

}  // namespace rivulet::cli
