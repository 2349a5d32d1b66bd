#pragma once
// Reading a job's status JSON (GET /v1/jobs/{id}, the items of GET /v1/jobs) without trusting
// every name to be exactly as documented: the progress block is read under the names the API
// documents and a few near variants, so a small rename on the daemon's side degrades the display
// instead of breaking it. Nothing here does I/O.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace ghostflow::cli {

struct ProgressView {
  std::optional<double> t;            // gamma_dot * t reached
  std::optional<double> end;          // gamma_dot * t_end, when the daemon or the spec says it
  std::optional<double> fraction;     // 0..1
  std::optional<double> steps_per_s;
  std::optional<double> eta_s;
  std::optional<double> wall_s;
  // After the job's own steps, while its companion run (outputs.error_estimate) goes: its gamma_dot t.
  std::optional<double> companion_t;
};

std::string job_status(const nlohmann::json& job);      // "" when absent
std::string job_id(const nlohmann::json& job);
std::string job_name(const nlohmann::json& job);        // "" when absent
std::string job_created(const nlohmann::json& job);     // as shown in a table: "2024-05-01 12:00:03"
ProgressView job_progress(const nlohmann::json& job);

// queued and running may still change; succeeded, failed and cancelled are final.
bool is_final(const std::string& status);

// "numerical_instability: ... (step 120, gd*t 0.24)" from a job's or a result's "error" member.
std::string error_text(const nlohmann::json& error);

}  // namespace ghostflow::cli
