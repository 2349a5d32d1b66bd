#include "commands.hpp"
#include "file_io.hpp"

#include "exit_codes.hpp"
#include "job_view.hpp"

#include <iostream>

namespace ghostflow::cli {

namespace {

// A job with "sweep" becomes many: the sweep id first, flushed (a script reading the first line
// should not wait for --wait), then the id of each child, one a line.
int submitted_sweep(const ApiClient& api, const nlohmann::json& answer, const CliOptions& o) {
  const nlohmann::json& sweep_id = answer["sweep_id"];
  const std::string id = sweep_id.is_string() ? sweep_id.get<std::string>() : sweep_id.dump();
  std::cout << id << std::endl;
  if (answer.contains("jobs") && answer["jobs"].is_array())
    for (const auto& child : answer["jobs"]) std::cout << (child.is_string() ? child.get<std::string>() : job_id(child)) << '\n';
  std::cout << std::flush;
  if (!o.submit_wait) return exit_code::ok;
  return wait_for_sweep(api, id, o.wait);
}

}  // namespace

int cmd_submit(const ApiClient& api, const CliOptions& o) {
  if (o.plan_tolerance) return submit_planned(api, o);
  // The daemon validates: sending the text as written keeps its line/column in a parse error.
  const std::string text = o.job_text.empty() ? read_input(o.job_file) : o.job_text;
  const nlohmann::json answer = api.submit(text, o.dry_run, o.priority);
  if (o.dry_run) {
    std::cout << answer.dump(2) << '\n';
    return exit_code::ok;
  }
  if (answer.is_object() && answer.contains("sweep_id") && !answer["sweep_id"].is_null())
    return submitted_sweep(api, answer, o);
  const std::string id = job_id(answer);
  if (id.empty()) throw ConnectionError(api.server().text, "the daemon accepted the job but sent no id");
  std::cout << id << std::endl;  // flushed now: a script reading the id should not wait for --wait
  if (!o.submit_wait) return exit_code::ok;
  return wait_for_job(api, id, o.wait);
}

}  // namespace ghostflow::cli
