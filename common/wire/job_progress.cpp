#include "job_progress.hpp"

namespace ghostflow::wire {

namespace {

using json = nlohmann::json;

template <class T>
void read(const json& j, const char* key, T& out) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) out = j[key].get<T>();
}

void read(const json& j, const char* key, std::optional<double>& out) {
  if (j.is_object() && j.contains(key) && j[key].is_number()) out = j[key].get<double>();
}

}  // namespace

json to_json(const JobProgress& p) {
  json j = {{"step", p.step}, {"steps_total", p.steps_total}, {"t", p.t},
            {"t_end", p.t_end}, {"fraction", p.fraction},      {"wall_s", p.wall_s}};
  if (p.steps_per_s) j["steps_per_s"] = *p.steps_per_s;
  if (p.eta_s) j["eta_s"] = *p.eta_s;
  if (p.companion_t) {
    j["phase"] = "companion";
    j["companion_t"] = *p.companion_t;
  }
  return j;
}

JobProgress progress_of(const json& j) {
  JobProgress p;
  read(j, "step", p.step);
  read(j, "steps_total", p.steps_total);
  read(j, "t", p.t);
  read(j, "t_end", p.t_end);
  read(j, "fraction", p.fraction);
  read(j, "wall_s", p.wall_s);
  read(j, "steps_per_s", p.steps_per_s);
  read(j, "eta_s", p.eta_s);
  read(j, "companion_t", p.companion_t);
  return p;
}

}  // namespace ghostflow::wire
