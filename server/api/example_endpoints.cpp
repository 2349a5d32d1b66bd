#include "api/example_endpoints.hpp"

#include "api/api_error.hpp"
#include "embedded_files.hpp"

namespace ghostflow::server {

ApiResponse example_jobs(ApiContext&, const ApiCall&) {
  // Built once: the examples are compiled in and never change while the daemon runs.
  static const ApiResponse answer = [] {
    using json = nlohmann::json;
    json list = json::array();
    for (const auto& f : embedded::example_jobs()) {
      json spec = json::parse(f.bytes, nullptr, false);
      if (!spec.is_object()) continue;  // not a job: nothing to offer
      std::string name(f.path.substr(0, f.path.rfind('.')));
      list.push_back({{"name", name}, {"file", f.path}, {"sweep", spec.contains("sweep")}, {"spec", spec}});
    }
    return json_response(200, {{"examples", list}});
  }();
  return answer;
}

}  // namespace ghostflow::server
