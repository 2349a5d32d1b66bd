#include "commands.hpp"

#include "exit_codes.hpp"
#include "job_view.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_submit(const ApiClient& api, const CliOptions& o) {
  // The daemon validates: sending the text as written keeps its line/column in a parse error.
  const std::string text = read_input(o.job_file);
  const nlohmann::json answer = api.submit(text, o.dry_run, o.priority);
  if (o.dry_run) {
    std::cout << answer.dump(2) << '\n';
    return exit_code::ok;
  }
  const std::string id = job_id(answer);
  if (id.empty()) throw ConnectionError(api.server().text, "the daemon accepted the job but sent no id");
  std::cout << id << std::endl;  // flushed now: a script reading the id should not wait for --wait
  if (!o.submit_wait) return exit_code::ok;
  return wait_for_job(api, id, o.wait);
}

}  // namespace ghostflow::cli
