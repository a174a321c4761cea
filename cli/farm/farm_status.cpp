// The state of a job folder's tasks, from logs and the queue (see farm_status.h).
#include "cli/farm/farm_status.h"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace rivulet::cli::farm {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const QueuedTask* queued(const std::vector<QueuedTask>& queue, const Submission* sub, int index) {
  if (sub == nullptr || sub->scheduler != "slurm") return nullptr;
  for (const QueuedTask& q : queue) {
    if (q.job_id == sub->job_id && q.index == index) return &q;
  }
  return nullptr;
}

TaskStatus task_status(const Stage& stage, const Task& task, const Submission* sub,
                       const std::vector<QueuedTask>& queue, bool local_running) {
  TaskStatus s;
  s.id = task.id;
  s.frames = task.last_frame - task.first_frame + 1;
  const LogSummary log = summarize_log(read_file(task.log), stage.name);
  s.detail = log.last_error;
  if (const QueuedTask* q = queued(queue, sub, task.index)) {
    const bool pending = q->state == "PENDING";
    s.state = pending ? "pending" : "running";
    s.frames_done = pending ? 0 : log.frames_done;
    s.detail = fmt::format("job {}_{} {}{}", q->job_id, q->index, q->state,
                           pending ? " (" + q->reason + ")" : "");
    return s;
  }
  if (log.end == "done") {
    s.state = "done";
    s.frames_done = s.frames;
  } else if (log.end == "failed" || log.end == "cancelled") {
    s.state = log.end;
    s.frames_done = log.frames_done;
  } else if (log.started) {
    s.state = sub != nullptr && sub->scheduler == "local" && local_running ? "running" : "killed";
    s.frames_done = log.frames_done;
  } else {
    s.state = sub != nullptr && sub->scheduler == "local" && local_running ? "pending" : "not run";
  }
  if (sub != nullptr && s.detail.empty() && sub->scheduler == "slurm") {
    s.detail = fmt::format("job {}_{}", sub->job_id, task.index);
  }
  return s;
}

}  // namespace

LogSummary summarize_log(const std::string& text, const std::string& stage) {
  LogSummary summary;
  std::istringstream lines(text);
  std::string line;
  const std::string frame_prefix = fmt::format("rivulet {}: frame ", stage);
  while (std::getline(lines, line)) {
    if (starts_with(line, "rivulet farm: task ") && line.find(" attempt ") != std::string::npos) {
      summary = LogSummary{};
      summary.started = true;
    } else if (starts_with(line, "rivulet farm: task ") && line.size() > 5 &&
               line.compare(line.size() - 5, 5, " done") == 0) {
      summary.end = "done";
    } else if (starts_with(line, "rivulet farm: task ") &&
               line.find(" failed after ") != std::string::npos) {
      summary.end = "failed";
    } else if (line.find("CANCELLED") != std::string::npos && summary.end.empty()) {
      summary.end = "cancelled";
    } else if (starts_with(line, frame_prefix)) {
      ++summary.frames_done;
    } else if (starts_with(line, "rivulet ERROR: ")) {
      summary.last_error = line;
    }
  }
  return summary;
}

std::vector<StageStatus> farm_status(const Manifest& m, const std::vector<Submission>& submissions,
                                     const std::vector<QueuedTask>& queue, bool local_running) {
  std::vector<StageStatus> out;
  for (const Stage& stage : m.stages) {
    StageStatus st;
    st.name = stage.name;
    for (const Task& task : stage.tasks) {
      const Submission* sub = latest_submission(submissions, stage.name, task.index);
      TaskStatus ts = task_status(stage, task, sub, queue, local_running);
      st.frames += ts.frames;
      st.done += ts.frames_done;
      const int left = ts.frames - ts.frames_done;
      if (ts.state == "running") {
        st.running += left;
      } else if (ts.state == "pending" || ts.state == "not run") {
        st.pending += left;
      } else if (ts.state != "done") {
        st.failed += left;
      }
      st.tasks.push_back(std::move(ts));
    }
    out.push_back(std::move(st));
  }
  return out;
}

std::string format_status(const Manifest& m, const std::vector<StageStatus>& stages) {
  std::string text = fmt::format("shot {}: frames {}-{}, job folder {}\n", m.shot_name,
                                 m.first_frame, m.last_frame, m.job_dir);
  text += fmt::format("{:<8} {:>6} {:>6} {:>6} {:>7} {:>7}\n", "stage", "frames", "done", "failed",
                      "running", "pending");
  for (const StageStatus& s : stages) {
    text += fmt::format("{:<8} {:>6} {:>6} {:>6} {:>7} {:>7}\n", s.name, s.frames, s.done, s.failed,
                        s.running, s.pending);
  }
  for (const StageStatus& s : stages) {
    for (const TaskStatus& t : s.tasks) {
      if (t.state == "done") continue;
      text += fmt::format("  {:<12} {:<9} {}/{} frames{}\n", t.id, t.state, t.frames_done, t.frames,
                          t.detail.empty() ? "" : "  " + t.detail);
    }
  }
  return text;
}

nlohmann::json status_json(const std::vector<StageStatus>& stages) {
  nlohmann::json out = nlohmann::json::array();
  for (const StageStatus& s : stages) {
    nlohmann::json tasks = nlohmann::json::array();
    for (const TaskStatus& t : s.tasks) {
      tasks.push_back({{"id", t.id},
                       {"state", t.state},
                       {"frames", t.frames},
                       {"framesDone", t.frames_done},
                       {"detail", t.detail}});
    }
    out.push_back({{"stage", s.name},
                   {"frames", s.frames},
                   {"done", s.done},
                   {"failed", s.failed},
                   {"running", s.running},
                   {"pending", s.pending},
                   {"tasks", tasks}});
  }
  return out;
}

}  // namespace rivulet::cli::farm
