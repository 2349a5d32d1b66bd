#pragma once
// GET /v1/users/me as text: who the daemon takes the caller for, their quotas and usage.
#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::cli {

// Lines "user: ...", "jobs: ...", "storage: ...", "limits: ...", each ending in a newline.
std::string user_text(const nlohmann::json& me);
// 1536 -> "1.5 KiB" (binary units, as the daemon's size options).
std::string format_bytes(double bytes);

}  // namespace ghostflow::cli
