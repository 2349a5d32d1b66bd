#pragma once
// The request target split into decoded path segments and query parameters (Boost.URL does the
// parsing and percent-decoding), and typed readers of the parameters that name the parameter and
// the accepted values when they refuse one.
#include "http/api_message.hpp"

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ghostflow::server {

struct RequestTarget {
  std::vector<std::string> segments;             // "/v1/jobs/3/" -> {"v1", "jobs", "3"}
  std::map<std::string, std::string> params;     // "?a=1&b" -> {"a": "1", "b": ""}
  const std::string* param(const std::string& key) const;
};

// nullopt: not an origin-form target ("/path?query").
std::optional<RequestTarget> parse_target(std::string_view target);

// Each returns the value (nullopt when the parameter is absent) or the 400 response refusing it.
template <class T>
using ParamOr = std::variant<std::optional<T>, ApiResponse>;
ParamOr<long long> integer_param(const RequestTarget& t, const std::string& key, long long min, long long max);
ParamOr<bool> bool_param(const RequestTarget& t, const std::string& key);
// Comma-separated list: "a,b" -> {"a", "b"}.
std::optional<std::vector<std::string>> list_param(const RequestTarget& t, const std::string& key);

ApiResponse invalid_parameter(const std::string& key, const std::string& message);

}  // namespace ghostflow::server
