#pragma once
// What one job asks of Slurm (cpus, memory, time limit), from its estimates.
#include "admission/cost_calibration.hpp"

#include <algorithm>

namespace ghostflow::sim {
struct Scene;
}

namespace ghostflow::server {

struct SlurmResources {
  int cpus = 1;                 // the job's threads
  long long memory_mib = 0;     // twice the memory estimate plus 512 MiB (the binary, FFTW's work arrays)
  long long time_minutes = 0;   // three times the cost model's run time plus 10 minutes
};
SlurmResources slurm_resources(const sim::Scene& scene, const CostConstants& cost);
// What a job array needs so that every task fits: each resource's largest value.
inline SlurmResources covering(const SlurmResources& a, const SlurmResources& b) {
  return {std::max(a.cpus, b.cpus), std::max(a.memory_mib, b.memory_mib), std::max(a.time_minutes, b.time_minutes)};
}

}  // namespace ghostflow::server
