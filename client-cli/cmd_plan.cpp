#include "commands.hpp"
#include "file_io.hpp"

#include "exit_codes.hpp"
#include "plan_view.hpp"

#include <iostream>

namespace ghostflow::cli {

namespace {

nlohmann::json job_of(const CliOptions& o) {
  const std::string text = read_input(o.job_file);
  nlohmann::json job = nlohmann::json::parse(text, nullptr, false);
  if (job.is_discarded()) throw LocalError("'" + o.job_file + "' is not JSON");
  return job;
}

}  // namespace

int cmd_plan(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = api.plan(job_of(o), *o.plan_tolerance, o.plan_quantity);
  std::cout << (o.as_json ? answer.dump(2) + "\n" : plan_text(answer));
  return exit_code::ok;
}

// submit --tolerance: plan, then submit the plan's choice with its companion and tolerance.
int submit_planned(const ApiClient& api, const CliOptions& o) {
  const nlohmann::json answer = api.plan(job_of(o), *o.plan_tolerance, o.plan_quantity);
  std::cerr << plan_text(answer);
  CliOptions planned = o;
  planned.plan_tolerance.reset();
  planned.job_text = planned_job(answer, *o.plan_tolerance, o.plan_quantity).dump();
  return cmd_submit(api, planned);
}

}  // namespace ghostflow::cli
