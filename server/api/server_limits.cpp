#include "api/server_limits.hpp"

#include "spec/field_reader.hpp"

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
  const double steps = std::round(scene.time.end / scene.time.dt);  // as the engine counts them
  if (steps > limits.max_steps)
    errors.push_back({"/time/dt", "limit_exceeded",
                      "end/dt = " + format_number(steps) + " steps exceeds this server's limit of " +
                          format_number(limits.max_steps) + " steps (--max-steps); increase dt or shorten end"});
  return errors;
}

}  // namespace ghostflow::server
