#include "admission/server_limits.hpp"

#include "spec/field_reader.hpp"

#include "admission/cost_model.hpp"

#include <unistd.h>

#include <cmath>

namespace ghostflow::server {

std::vector<spec::SpecError> check_limits(const sim::Scene& scene, const ServerLimits& limits) {
  using spec::format_number;
  std::vector<spec::SpecError> errors;
  if (scene.domain.grid > limits.max_grid)
    errors.push_back({"/domain/grid", "limit_exceeded",
                      "grid " + std::to_string(scene.domain.grid) + " exceeds this server's limit of " +
                          std::to_string(limits.max_grid) + " (--max-grid)"});
  for (std::size_t c = 0; c < scene.capsules.size(); ++c) {
    const int n = scene.capsules[c].mesh.n;
    if (n > limits.max_mesh_n)
      errors.push_back({scene.capsules.size() > 1 ? "/capsules/" + std::to_string(c) + "/mesh/n" : "/capsule/mesh/n",
                        "limit_exceeded",
                        "mesh n " + std::to_string(n) + " exceeds this server's limit of " +
                            std::to_string(limits.max_mesh_n) + " (--max-mesh-n)"});
  }
  const long long memory = estimate_memory(scene);
  const auto mib = [](long long bytes) { return format_number(double(bytes) / (1 << 20)) + " MiB"; };
  if (limits.max_job_memory > 0 && memory > limits.max_job_memory)
    errors.push_back({"", "limit_exceeded",
                      "the job needs about " + mib(memory) + " (fluid, mesh and outputs) and this server's limit per job "
                      "is " + mib(limits.max_job_memory) + " (--max-job-memory); use a coarser grid or mesh, or fewer outputs"});
  else if (limits.memory_budget > 0 && memory > limits.memory_budget)
    errors.push_back({"", "limit_exceeded",
                      "the job needs about " + mib(memory) + " (fluid, mesh and outputs), more than this server's whole "
                      "memory budget of " + mib(limits.memory_budget) + " (--memory-budget)"});
  const double steps = std::round(scene.time.end / scene.time.dt);  // as the engine counts them
  if (steps > limits.max_steps)
    errors.push_back({"/time/dt", "limit_exceeded",
                      std::string(scene.time.dt_auto ? "\"auto\" predicts dt = " + format_number(scene.time.dt) + ", so " : "") +
                          "end/dt = " + format_number(steps) + " steps exceeds this server's limit of " +
                          format_number(limits.max_steps) + " steps (--max-steps); increase dt or shorten end"});
  return errors;
}

}  // namespace ghostflow::server

namespace ghostflow::server {

void resolve_memory_defaults(ServerLimits& limits) {
  if (limits.memory_budget <= 0) {
    const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
    limits.memory_budget = pages > 0 && page > 0 ? (long long)(0.75 * double(pages) * double(page)) : (8LL << 30);
  }
  if (limits.max_job_memory <= 0) limits.max_job_memory = limits.memory_budget;
}

}  // namespace ghostflow::server
