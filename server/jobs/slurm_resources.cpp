#include "jobs/slurm_resources.hpp"

#include "admission/cost_model.hpp"

#include <algorithm>
#include <cmath>

namespace ghostflow::server {

SlurmResources slurm_resources(const sim::Scene& scene, const CostConstants& cost) {
  constexpr long long MiB = 1LL << 20;
  SlurmResources r;
  r.cpus = std::max(1, scene.numerics.threads);
  r.memory_mib = (2 * estimate_memory(scene) + MiB - 1) / MiB + 512;
  r.time_minutes = std::lround(std::ceil(3 * estimate_cost(scene, cost).run_time_s / 60)) + 10;
  return r;
}

}  // namespace ghostflow::server
