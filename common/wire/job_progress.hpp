#pragma once
// A job's progress as the daemon stores and serves it (GET /v1/jobs/{id} "progress") and as the
// clients read it: one shape, encoded and decoded here, so that neither side guesses the other's
// names.
//   {"step", "steps_total", "t" (gamma_dot t), "t_end", "fraction", "wall_s",
//    "steps_per_s" and "eta_s" once a rate is known,
//    "phase": "companion" and "companion_t" while the companion run goes (t then stays at t_end)}
#include <nlohmann/json.hpp>

#include <optional>

namespace ghostflow::wire {

struct JobProgress {
  long step = 0;
  long steps_total = 0;
  double t = 0;
  double t_end = 0;
  double fraction = 0;
  double wall_s = 0;
  std::optional<double> steps_per_s, eta_s;
  std::optional<double> companion_t;
};

nlohmann::json to_json(const JobProgress& p);
// A progress object; a field that is absent (or not a number) keeps its default.
JobProgress progress_of(const nlohmann::json& j);

}  // namespace ghostflow::wire
