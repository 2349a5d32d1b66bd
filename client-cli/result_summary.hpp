#pragma once
// The few lines `ghostflow wait` ends with: how the run ended, the final Taylor deformation, how far
// it is from linear theory when the job asked for that comparison, and what it cost.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

// From a result JSON (GET /v1/jobs/{id}/result). Each line ends with '\n'.
std::string result_summary(const nlohmann::json& result);

// From a status JSON, when the daemon has no result to give (a job cancelled while queued).
std::string status_summary(const nlohmann::json& job);

}  // namespace ghostflow::cli
