// The commands that show or change sweeps: sweeps (the list), sweep (one, and --cancel).
#include "commands.hpp"

#include "exit_codes.hpp"
#include "sweep_view.hpp"

#include <iostream>

namespace ghostflow::cli {

int cmd_sweeps(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = api.sweeps(o.list);
  if (o.as_json) std::cout << answer.dump(2) << '\n';
  else std::cout << sweeps_table(answer, o.list.offset);
  return exit_code::ok;
}

int cmd_sweep(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = o.cancel_sweep ? api.cancel_sweep(o.id) : api.sweep(o.id);
  if (o.as_json) std::cout << answer.dump(2) << '\n';
  else std::cout << (o.cancel_sweep ? sweep_cancel_text(o.id, answer) : sweep_jobs_table(answer));
  return exit_code::ok;
}

}  // namespace ghostflow::cli
