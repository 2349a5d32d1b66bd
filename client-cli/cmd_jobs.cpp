// The commands that show or change one job, or list them: list, status, cancel.
#include "commands.hpp"

#include "exit_codes.hpp"
#include "job_table.hpp"
#include "job_view.hpp"
#include "progress_bar.hpp"
#include "text_format.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_list(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = api.list(o.list);
  if (o.as_json) std::cout << answer.dump(2) << '\n';
  else std::cout << jobs_table(answer, o.list.offset);
  return exit_code::ok;
}

int cmd_status(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json job = api.job(o.id);
  if (o.as_json) {
    std::cout << job.dump(2) << '\n';
    return exit_code::ok;
  }
  const std::string status = job_status(job);
  std::cout << "id:       " << job_id(job) << '\n';
  if (const auto name = job_name(job); !name.empty()) std::cout << "name:     " << name << '\n';
  std::cout << "status:   " << status << '\n';
  const ProgressView p = job_progress(job);
  if (p.fraction || p.t) std::cout << "progress: " << progress_text(p, status == "running") << '\n';
  if (const auto created = job_created(job); !created.empty()) std::cout << "created:  " << created << '\n';
  if (job.contains("error") && !job["error"].is_null()) std::cout << "error:    " << error_text(job["error"]) << '\n';
  return exit_code::ok;
}

int cmd_cancel(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = api.cancel(o.id);
  // The daemon answers with the job as it now stands; a running job may need a step to stop.
  const std::string status = job_status(answer);
  std::cout << o.id << ": " << (status.empty() ? "cancel requested" : status) << '\n';
  return exit_code::ok;
}

}  // namespace ghostflow::cli
