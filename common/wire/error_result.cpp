#include "error_result.hpp"

namespace ghostflow::wire {

nlohmann::json error_json(const std::string& code, const std::string& message) {
  return {{"code", code}, {"message", message}};
}

nlohmann::json error_result(long long id, const std::string& status, const nlohmann::json& normalised_spec,
                            const nlohmann::json& error) {
  return {{"id", std::to_string(id)}, {"status", status}, {"spec", normalised_spec}, {"error", error}};
}

}  // namespace ghostflow::wire
