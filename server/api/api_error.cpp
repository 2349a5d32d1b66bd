#include "api/api_error.hpp"

#include "wire/result_json.hpp"

namespace ghostflow::server {

ApiResponse json_response(int status, const nlohmann::json& body) {
  return {status, "application/json", body.dump(), {}};
}

ApiResponse api_error(int status, const std::string& code, const std::string& message, const std::string& path) {
  return json_response(status, {{"error", {{"code", code}, {"message", message}, {"path", path}}}});
}

ApiResponse spec_error_response(const spec::SpecException& e) { return json_response(422, wire::spec_error_json(e)); }

}  // namespace ghostflow::server
