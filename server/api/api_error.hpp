#pragma once
// Every API error has one shape: {"error": {"code": stable id, "message": for a person, "path":
// the JSON pointer it is about, "" when none}}, sent with the status that says what kind of
// error it is (400 unreadable request, 404 unknown, 409 wrong state, 413 too large, 422 invalid
// job, 503 full).
#include "http/api_message.hpp"
#include "spec/spec_error.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ghostflow::server {

ApiResponse json_response(int status, const nlohmann::json& body);
// The status comes from the one table of error codes (common/wire/error_codes.hpp).
ApiResponse api_error(const std::string& code, const std::string& message, const std::string& path = "");
// 422 with every error of the spec (wire::spec_error_json).
ApiResponse spec_error_response(const spec::SpecException& e);

}  // namespace ghostflow::server
