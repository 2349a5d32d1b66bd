#pragma once
// The result of a job that ended without running to its end (cancelled before it started, failed
// before its first step, lost to crashes, stopped by the daemon): its id, status, normalised spec
// and error, the same shape as a run's result without the parts only a run produces.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::wire {

// {"code", "message"}: what an error holds at least.
nlohmann::json error_json(const std::string& code, const std::string& message);

// {"id", "status", "spec", "error"}.
nlohmann::json error_result(long long id, const std::string& status, const nlohmann::json& normalised_spec,
                            const nlohmann::json& error);

}  // namespace ghostflow::wire
