#pragma once
// Timestamps: the store keeps Unix seconds (REAL, microsecond resolution, sortable and easy in
// SQL); the API shows ISO 8601 UTC ("2025-03-01T12:00:00.123456Z").
#include <string>

namespace ghostflow::server {

double unix_now();
std::string iso8601(double unix_seconds);

}  // namespace ghostflow::server
