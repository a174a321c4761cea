// JOBDIR/submissions.json (see submissions.h).
#include "cli/farm/submissions.h"

#include <algorithm>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rivulet/core/atomic_file.h"
#include "rivulet/core/error.h"

namespace rivulet::cli::farm {
namespace {

std::string path_of(const std::string& job_dir) {
  return job_dir + "/submissions.json";
}

}  // namespace

std::vector<Submission> read_submissions(const std::string& job_dir) {
  const std::string path = path_of(job_dir);
  std::ifstream in(path);
  if (!in) return {};
  try {
    nlohmann::json j;
    in >> j;
    std::vector<Submission> out;
    for (const nlohmann::json& s : j.at("submissions")) {
      out.push_back({s.at("scheduler"), s.at("stage"), s.at("jobId"),
                     s.at("indices").get<std::vector<int>>()});
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(fmt::format("{}: not a valid submissions file: {}", path, e.what()));
  }
}

void append_submissions(const std::string& job_dir, const std::vector<Submission>& added) {
  std::vector<Submission> all = read_submissions(job_dir);
  all.insert(all.end(), added.begin(), added.end());
  nlohmann::json list = nlohmann::json::array();
  for (const Submission& s : all) {
    list.push_back({{"scheduler", s.scheduler},
                    {"stage", s.stage},
                    {"jobId", s.job_id},
                    {"indices", s.indices}});
  }
  core::write_file_atomically(path_of(job_dir),
                              nlohmann::json{{"submissions", list}}.dump(2) + "\n");
}

const Submission* latest_submission(const std::vector<Submission>& all, const std::string& stage,
                                    int index) {
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    if (it->stage == stage &&
        std::find(it->indices.begin(), it->indices.end(), index) != it->indices.end()) {
      return &*it;
    }
  }
  return nullptr;
}

}  // namespace rivulet::cli::farm
