#include "api/api_error.hpp"

#include "wire/error_codes.hpp"
#include "wire/result_json.hpp"

namespace ghostflow::server {

ApiResponse json_response(int status, const nlohmann::json& body) {
  // Messages may quote what a client sent (a query parameter, a field name): bytes that are not
  // UTF-8 become U+FFFD instead of making the dump throw.
  return {status, "application/json", body.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), {}};
}

ApiResponse api_error(const std::string& code, const std::string& message, const std::string& path) {
  return json_response(wire::http_status_of(code), {{"error", {{"code", code}, {"message", message}, {"path", path}}}});
}

ApiResponse spec_error_response(const spec::SpecException& e) { return json_response(422, wire::spec_error_json(e)); }

}  // namespace ghostflow::server
